// What `rockfrac calibrate` (app/study/calibration.h) sets and writes: the scenario keys of a
// set of lever values, iterations.csv, report.md and the calibrated granite as an include file.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/config/calibration_targets.h"
#include "app/study/calibration_fit.h"

namespace rockfrac::app {

// The minerals every *_scale lever multiplies (their ratios, hence quartz > feldspar >
// biotite, stay as in the base scenario; their volume fractions are not touched).
const std::vector<std::string>& calibrated_minerals();

// The scenario keys and values (SI) of `values` (CalibrationPlan::levers order): each scale
// times the key's value in `base` for every mineral, the shear_tension_factor as it is.
std::vector<std::pair<std::string, double>> lever_settings(const CalibrationPlan& plan,
                                                           const ScenarioConfig& base,
                                                           const std::vector<double>& values);
// The same as --set overrides (key=value, the value in the key's unit).
std::vector<Override> lever_overrides(const CalibrationPlan& plan, const ScenarioConfig& base,
                                      const std::vector<double>& values);

// The index of the best iteration: the first within every tolerance, else the one whose
// largest |measured - value| / tolerance is the smallest.
std::size_t best_iteration(const CalibrationPlan& plan, const std::vector<FitIteration>& history);

// iterations.csv: iteration, the levers by name, ucs_Pa, brazilian_Pa, ucs_over_brazilian,
// youngs_modulus_Pa, then ucs_within, brazilian_within, youngs_modulus_within,
// ratio_within (1/0; empty for a target the file does not fit).
std::string iterations_csv(const CalibrationPlan& plan, const std::vector<FitIteration>& history);

// report.md: the targets with their provenance, the levers, one row per iteration (levers,
// UCS, BTS, UCS / BTS, E, within-tolerance flags) and `outcome` (how it ended and why).
std::string calibration_markdown(const CalibrationPlan& plan,
                                 const std::vector<FitIteration>& history,
                                 const std::string& outcome);

// A scenario include file with the keys of lever_settings (schema_version, [minerals.*],
// [solver]); `header` lines become comments at the top.
std::string granite_include(const CalibrationPlan& plan, const ScenarioConfig& base,
                            const std::vector<double>& values,
                            const std::vector<std::string>& header);

}  // namespace rockfrac::app
