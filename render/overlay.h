// render::Overlay: the plain data of the headless Dear ImGui panels drawn over a frame
// (style-anchors.md R11). Values are SI; the panels show them with SI prefixes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rockfrac::render {

// A live x-y curve (force against displacement, or stress against strain) with a marker.
struct Curve {
  std::string title;             // e.g. "Platen stress vs nominal strain"
  std::string x_label, x_unit;   // e.g. "strain", "" (dimensionless) or "displacement", "m"
  std::string y_label, y_unit;   // e.g. "stress", "Pa"
  std::vector<double> x, y;      // the history so far, same length
  std::ptrdiff_t marker = -1;    // index of the present point; -1: the last point
};

struct Parameter {
  std::string name;   // e.g. "damage.m"
  std::string value;  // already formatted by the caller, e.g. "9 [P]"
};

struct Overlay {
  std::string scenario;                    // scenario name
  double strain_rate = 0.0;                // nominal strain rate [1/s]
  double time = 0.0;                       // simulated time [s]
  double nominal_strain = 0.0;             // platen approach / specimen height [-]
  std::string load_name = "Platen stress"; // or "Platen force"
  double load = 0.0;                       // in load_unit
  std::string load_unit = "Pa";            // SI unit of load ("Pa", "N", "N/m")
  Curve curve;
  std::vector<Parameter> parameters;       // the live-parameter panel
  std::string message;                     // status line, e.g. a scenario-reload error
  bool message_is_error = false;           // shown in red when true
};

}  // namespace rockfrac::render
