#include "app/config/scenario_config.h"

namespace rockfrac::app {

const std::array<std::string_view, render_field_count>& render_field_names() {
  static const std::array<std::string_view, render_field_count> names = {
      "damage", "mineral", "sxx", "syy", "sxy", "pressure", "velocity", "plastic_strain"};
  return names;
}

std::string_view render_field_name(RenderField field) {
  return render_field_names()[static_cast<int>(field)];
}

std::optional<RenderField> render_field_from_name(std::string_view name) {
  const auto& names = render_field_names();
  for (int i = 0; i < render_field_count; ++i)
    if (names[i] == name) return static_cast<RenderField>(i);
  return std::nullopt;
}

bool is_scalar_field(RenderField field) { return field != RenderField::mineral; }

std::array<ColourRange, render_field_count> OutputConfig::default_colour_ranges() {
  std::array<ColourRange, render_field_count> r{};
  r[static_cast<int>(RenderField::damage)] = {false, 0.0, 1.0};  // D in [0, 1]
  for (RenderField stress : {RenderField::sxx, RenderField::syy, RenderField::sxy})
    r[static_cast<int>(stress)] = {true, -200.0e6, 200.0e6};  // [Pa] ~ sigma_c of feldspar
  r[static_cast<int>(RenderField::pressure)] = {true, -50.0e6, 200.0e6};  // [Pa]
  r[static_cast<int>(RenderField::velocity)] = {true, 0.0, 5.0};          // [m/s] ~ fastest platen
  r[static_cast<int>(RenderField::plastic_strain)] = {true, 0.0, 0.01};   // [-] ~ eps_f_min
  return r;
}

std::vector<std::string> mineral_names() {
  std::vector<std::string> names;
  for (const MineralProperties& m : default_granite_minerals()) names.push_back(m.name);
  return names;
}

}  // namespace rockfrac::app
