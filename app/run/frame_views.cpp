#include "app/run/frame_views.h"

#include <algorithm>
#include <cmath>

#include "app/config/config_schema.h"
#include "engine/format.h"
#include "engine/specimen/lattice.h"
#include "render/figures.h"

namespace rockfrac::app {

namespace {

render::ColorMap field_colormap(RenderField field) {
  return render_field_info(field).kind == RenderFieldKind::diverging ? render::ColorMap::coolwarm
                                                                     : render::ColorMap::viridis;
}

// "av_alpha = 1 (live)": the key's last part (the panel is narrow), its value, and whether an
// edit of the scenario applies at once.
void add_parameter(std::vector<render::Parameter>& out, const ScenarioConfig& c,
                   const std::string& key) {
  const Param* p = find_param(key);
  std::string value = format_plain_value(*p, p->get(c));
  if (p->reload == Reload::live) value += " (live)";
  out.push_back({key.substr(key.rfind('.') + 1), value});
}

}  // namespace

std::vector<double> field_values(RenderField field, const State& s) {
  const std::size_t n = s.size();
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (field) {  // the value column of app/config/render_fields.h
#define ROCKFRAC_RENDER_FIELD_VALUE(id, label, unit, key_unit, kind, automatic, min, max, value, \
                                    description)                                                 \
  case RenderField::id:                                                                          \
    v[i] = value;                                                                                \
    break;
      ROCKFRAC_RENDER_FIELDS(ROCKFRAC_RENDER_FIELD_VALUE)
#undef ROCKFRAC_RENDER_FIELD_VALUE
    }
  }
  return v;
}

std::string field_unit(RenderField field) { return std::string(render_field_info(field).unit); }

std::string field_label(RenderField field) { return std::string(render_field_info(field).label); }

namespace {

// The world box the camera shows before its margin [m].
struct WorldBox {
  double x_min, x_max, y_min, y_max;
};
WorldBox framed_box(const Model& m, double platen_thickness, double half) {
  const Extent& e = m.sample_extent;
  WorldBox b{e.x_min - half, e.x_max + half, e.y_min - half, e.y_max + half};
  if (m.platens.enabled) {  // show the platens' start planes and part of the bars
    b.y_max = std::max(b.y_max, m.platens.start_y[0] + 0.5 * platen_thickness);
    b.y_min = std::min(b.y_min, m.platens.start_y[1] - 0.5 * platen_thickness);
  }
  return b;
}

}  // namespace

FrameGeometry frame_geometry(const Model& m, const ScenarioConfig& config) {
  const OutputConfig& output = config.output;
  FrameGeometry g;
  g.width = output.image_width;
  g.height = output.image_height;
  g.layout = render::frame_layout(g.width, g.height, output.overlay);
  const Extent& e = m.sample_extent;
  g.platen_thickness = 0.04 * std::max(e.width(), e.height());
  g.splat_half_width = splat_half_width(config.simulation.lattice);
  const WorldBox b = framed_box(m, g.platen_thickness, g.splat_half_width);
  g.camera = render::fit_camera(b.x_min, b.x_max, b.y_min, b.y_max, frame_margin_fraction,
                                g.layout.plot_area);
  return g;
}

render::PixelRect specimen_pixels(const Model& m, const ScenarioConfig& config) {
  const FrameGeometry g = frame_geometry(m, config);
  const WorldBox b = framed_box(m, g.platen_thickness, g.splat_half_width);
  const double margin = frame_margin_fraction * std::max(b.x_max - b.x_min, b.y_max - b.y_min);
  const render::PixelPoint top_left =
      render::world_to_pixel(g.camera, g.layout.plot_area, b.x_min - margin, b.y_max + margin);
  const render::PixelPoint bottom_right =
      render::world_to_pixel(g.camera, g.layout.plot_area, b.x_max + margin, b.y_min - margin);
  render::PixelRect r;
  r.x = std::max(0, static_cast<int>(std::floor(top_left.column)));
  r.y = std::max(0, static_cast<int>(std::floor(top_left.row)));
  r.width = std::min(g.width, static_cast<int>(std::ceil(bottom_right.column))) - r.x;
  r.height = std::min(g.height, static_cast<int>(std::ceil(bottom_right.row))) - r.y;
  return r;
}

render::View field_view(RenderField field, const Model& m, const State& s,
                        const OutputConfig& output, const FrameGeometry& g) {
  render::View view;
  std::vector<int> kept;
  kept.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) kept.push_back(static_cast<int>(i));
  view.x.reserve(kept.size());
  view.y.reserve(kept.size());
  for (const int i : kept) {
    view.x.push_back(s.x[i]);
    view.y.push_back(s.y[i]);
  }
  view.splat_radius = g.splat_half_width;
  view.camera = g.camera;
  view.plot_area = g.layout.plot_area;
  view.color_bar.area = g.layout.color_bar;
  view.color_bar.label = field_label(field);
  view.color_bar.unit = field_unit(field);
  if (field == RenderField::mineral) {
    view.kind = render::FieldKind::category;
    std::vector<std::string> names;
    for (const MineralProperties& p : m.minerals) names.push_back(p.name);
    view.category.palette = render::mineral_palette(names);
    for (const int i : kept) view.category.categories.push_back(m.mineral[i]);
  } else {
    view.kind = render::FieldKind::scalar;
    const std::vector<double> all = field_values(field, s);
    for (const int i : kept) view.scalar.values.push_back(all[i]);
    view.scalar.colormap = field_colormap(field);
    const ColourRange& range = output.range(field);
    const render::ValueRange r =
        range.automatic ? render::data_range(view.scalar.values,
                                             view.scalar.colormap == render::ColorMap::coolwarm)
                        : render::ValueRange{range.min, range.max};
    view.scalar.lo = r.lo;
    view.scalar.hi = r.hi;
  }
  if (m.platens.enabled) {
    view.platens.shown = true;
    view.platens.top_y = s.platen_y[0];
    view.platens.bottom_y = s.platen_y[1];
    view.platens.thickness = g.platen_thickness;
  }
  view.annotations.push_back(field_label(field));
  if (!output.overlay)  // without the overlay's run panel, the time goes on the frame
    view.annotations.push_back("t = " + format_significant(s.time * 1e6, 6) + " us");
  return view;
}

render::Overlay run_overlay(const OverlayInputs& in) {
  const ScenarioConfig& c = *in.config;
  const Model& m = *in.model;
  render::Overlay o;
  o.scenario = in.scenario;
  o.strain_rate = c.simulation.loading.strain_rate;
  o.time = in.state->time;
  const bool loaded = m.test != LoadingTest::none;
  o.load_name = loaded ? "Platen stress" : "Kinetic energy";
  o.load_unit = loaded ? "Pa" : "J/m";
  o.curve = loaded
                ? render::Curve{"Platen stress vs nominal strain",
                                "strain",
                                "",
                                "stress",
                                "Pa",
                                {},
                                {},
                                -1}
                : render::Curve{"Kinetic energy vs time", "time", "s", "energy", "J/m", {}, {}, -1};
  for (const CurveRow& row : *in.curves) {
    o.curve.x.push_back(loaded ? row.nominal_strain : row.time);
    o.curve.y.push_back(loaded ? row.stress_average : row.kinetic_energy);
  }
  if (!in.curves->empty()) {
    o.nominal_strain = in.curves->back().nominal_strain;
    o.load = o.curve.y.back();
  }
  for (const char* key : {"loading.strain_rate", "solver.av_alpha", "solver.av_beta",
                          "solver.smoothing", "lattice.spacing", "lattice.arrangement",
                          "solver.smoothing_length_ratio", "solver.material"})
    add_parameter(o.parameters, c, key);
  add_parameter(o.parameters, c,
                c.output.frame_every == FrameSchedule::strain ? "output.frame_strain_interval"
                                                              : "output.frame_time_interval");
  o.parameters.push_back({"particles", std::to_string(m.particle_count)});
  o.parameters.push_back({"dt", format_significant(m.dt, 4) + " s"});
  o.message = in.message;
  o.message_is_error = in.message_is_error;
  return o;
}

}  // namespace rockfrac::app
