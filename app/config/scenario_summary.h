// The human summary of a resolved scenario printed by `rockfrac check`: specimen, particle
// count, loading (platen speed, ramp time), stop criteria and outputs, each derived number
// with the formula it comes from.
#pragma once

#include <string>

#include "app/config/scenario.h"

namespace rockfrac::app {

std::string scenario_summary(const LoadedScenario& scenario);

}  // namespace rockfrac::app
