#include "app/config/scenario_config.h"

namespace rockfrac::app {

const std::array<RenderFieldInfo, render_field_count>& render_fields() {
#define ROCKFRAC_RENDER_FIELD_INFO(id, label, unit, key_unit, kind, automatic, min, max, value,    \
                                   description)                                                    \
  RenderFieldInfo{#id,        label, unit, key_unit, RenderFieldKind::kind, {automatic, min, max}, \
                  description},
  static const std::array<RenderFieldInfo, render_field_count> fields = {
      ROCKFRAC_RENDER_FIELDS(ROCKFRAC_RENDER_FIELD_INFO)};
#undef ROCKFRAC_RENDER_FIELD_INFO
  return fields;
}

const RenderFieldInfo& render_field_info(RenderField field) {
  return render_fields()[static_cast<int>(field)];
}

std::string_view render_field_name(RenderField field) { return render_field_info(field).name; }

std::optional<RenderField> render_field_from_name(std::string_view name) {
  for (int i = 0; i < render_field_count; ++i)
    if (render_fields()[i].name == name) return static_cast<RenderField>(i);
  return std::nullopt;
}

bool is_scalar_field(RenderField field) {
  return render_field_info(field).kind != RenderFieldKind::category;
}

std::array<ColourRange, render_field_count> OutputConfig::default_colour_ranges() {
  std::array<ColourRange, render_field_count> r{};
  for (int i = 0; i < render_field_count; ++i) r[i] = render_fields()[i].default_range;
  return r;
}

std::vector<std::string> mineral_names() {
  std::vector<std::string> names;
  for (const MineralProperties& m : default_granite_minerals()) names.push_back(m.name);
  return names;
}

}  // namespace rockfrac::app
