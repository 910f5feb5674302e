// The parameter table of scenario files, built once by schema() (app/config/config_schema.h);
// private to app/config/config_schema.cpp and schema_table.cpp.
#pragma once

#include <vector>

#include "app/config/config_schema.h"

namespace rockfrac::app {

// Every key of a scenario file, in the order of docs/scenarios.md.
std::vector<Param> build_schema();

}  // namespace rockfrac::app
