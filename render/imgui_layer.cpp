#include "render/imgui_layer.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "render/format.h"

namespace rockfrac::render::detail {
namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
    ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoFocusOnAppearing |
    ImGuiWindowFlags_NoInputs;

constexpr ImU32 kCurveColor = IM_COL32(110, 190, 255, 255);
constexpr ImU32 kMarkerColor = IM_COL32(255, 150, 40, 255);
constexpr ImU32 kAxisColor = IM_COL32(160, 160, 160, 255);
constexpr ImU32 kErrorColor = IM_COL32(255, 90, 80, 255);
constexpr ImU32 kStatusColor = IM_COL32(200, 200, 200, 255);

ImU32 to_imgui(Rgb8 c) { return IM_COL32(c.r, c.g, c.b, 255); }
ImVec2 corner(int x, int y) { return {static_cast<float>(x), static_cast<float>(y)}; }

// "label [MPa]", or just "label" for a dimensionless quantity.
std::string label_with_unit(const std::string& label, const SiScale& scale,
                            const std::string& unit) {
  return unit.empty() ? label : label + " [" + scale.prefix + unit + "]";
}

// Above a colour bar or legend, moved left as far as needed to stay inside the frame.
void draw_bar_title(ImDrawList* list, const PixelRect& area, ImU32 ink, const std::string& text) {
  const float width = ImGui::CalcTextSize(text.c_str()).x;
  const float right_limit = ImGui::GetIO().DisplaySize.x - 2.0f;
  const float x = std::max(0.0f, std::min(static_cast<float>(area.x), right_limit - width));
  list->AddText(ImVec2(x, static_cast<float>(area.y + 4)), ink, text.c_str());
}

// Annotation lines at the top-left of the plot area, clipped to it.
void draw_annotations(ImDrawList* list, const View& view) {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const PixelRect& plot = view.plot_area;
  list->PushClipRect(corner(plot.x, plot.y), corner(plot.x + plot.width, plot.y + plot.height),
                     true);
  for (std::size_t i = 0; i < view.annotations.size(); ++i) {
    const ImVec2 at(static_cast<float>(view.plot_area.x + 6),
                    static_cast<float>(view.plot_area.y + 4) + line * static_cast<float>(i));
    list->AddText(at, to_imgui(view.text_color), view.annotations[i].c_str());
  }
  list->PopClipRect();
}

void draw_scalar_bar(ImDrawList* list, const View& view) {
  const PixelRect& area = view.color_bar.area;
  const PixelRect strip = color_bar_strip(area);
  const ImU32 ink = to_imgui(view.text_color);
  const double lo = view.scalar.lo, hi = view.scalar.hi;
  const SiScale scale = si_scale(std::max(std::fabs(lo), std::fabs(hi)), view.color_bar.unit);
  draw_bar_title(list, area, ink, label_with_unit(view.color_bar.label, scale, view.color_bar.unit));
  list->AddRect(corner(strip.x - 1, strip.y - 1),
                corner(strip.x + strip.width + 1, strip.y + strip.height + 1), ink);
  constexpr int kTicks = 4;  // five labels: lo, quarters, hi
  const float half_text = 0.5f * ImGui::GetTextLineHeight();
  for (int k = 0; k <= kTicks; ++k) {
    const double value = lo + (hi - lo) * k / kTicks;
    const float y = static_cast<float>(strip.y) +
                    static_cast<float>(strip.height) * (1.0f - static_cast<float>(k) / kTicks);
    const float right = static_cast<float>(strip.x + strip.width + 1);
    list->AddLine(ImVec2(right, y), ImVec2(right + 4, y), ink);
    list->AddText(ImVec2(right + 7, y - half_text), ink,
                  format_scaled(value, scale, "", 3).c_str());
  }
}

void draw_legend(ImDrawList* list, const View& view) {
  const PixelRect& area = view.color_bar.area;
  const ImU32 ink = to_imgui(view.text_color);
  draw_bar_title(list, area, ink, view.color_bar.label);
  const float half_text = 0.5f * ImGui::GetTextLineHeight();
  for (std::size_t i = 0; i < view.category.palette.size(); ++i) {
    const PixelRect s = legend_swatch(area, static_cast<int>(i));
    list->AddRect(corner(s.x - 1, s.y - 1), corner(s.x + s.width + 1, s.y + s.height + 1), ink);
    list->AddText(ImVec2(static_cast<float>(s.x + s.width + 6),
                         static_cast<float>(s.y) + 0.5f * static_cast<float>(s.height) - half_text),
                  ink, view.category.palette[i].name.c_str());
  }
}

void begin_panel(const char* title, const PixelRect& r, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(corner(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(corner(r.width, r.height), ImGuiCond_Always);
  ImGui::Begin(title, nullptr, kPanelFlags | extra);
}

void draw_run_panel(const Overlay& o, const PixelRect& r) {
  begin_panel("Run", r);
  ImGui::Text("Scenario: %s", o.scenario.c_str());
  ImGui::Text("Strain rate: %.4g /s", o.strain_rate);
  ImGui::Text("Time: %s", format_si(o.time, "s").c_str());
  ImGui::Text("Nominal strain: %.4g", o.nominal_strain);  // fits the narrowest panel (220 px)
  ImGui::Text("%s: %s", o.load_name.c_str(), format_si(o.load, o.load_unit).c_str());
  ImGui::End();
}

std::size_t point_count(const Curve& curve) { return std::min(curve.x.size(), curve.y.size()); }

// The point the marker is on: curve.marker, or the last point when it is -1.
std::optional<std::size_t> marker_point(const Curve& curve) {
  const auto n = static_cast<std::ptrdiff_t>(point_count(curve));
  const std::ptrdiff_t m = curve.marker >= 0 ? curve.marker : n - 1;
  if (m < 0 || m >= n) return std::nullopt;
  return static_cast<std::size_t>(m);
}

struct AxisRange {
  double lo = 0.0, hi = 1.0;  // always includes 0 and has hi > lo
};

AxisRange axis_range(const std::vector<double>& values) {
  AxisRange range{0.0, 0.0};
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    range.lo = std::min(range.lo, v);
    range.hi = std::max(range.hi, v);
  }
  if (!(range.hi > range.lo)) range.hi = range.lo + 1.0;
  return range;
}

// The curve in the rectangle [lo, hi] of the current window's draw list.
void plot_curve(const Curve& curve, ImVec2 lo, ImVec2 hi) {
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->AddRect(lo, hi, kAxisColor);
  const AxisRange xr = axis_range(curve.x), yr = axis_range(curve.y);
  const auto at = [&](std::size_t i) {
    const double fx = (curve.x[i] - xr.lo) / (xr.hi - xr.lo);
    const double fy = (curve.y[i] - yr.lo) / (yr.hi - yr.lo);
    return ImVec2(lo.x + static_cast<float>(fx) * (hi.x - lo.x),
                  hi.y - static_cast<float>(fy) * (hi.y - lo.y));
  };
  const std::size_t n = point_count(curve);
  // at most about 4 points per pixel column: the polyline looks the same and stays small
  const std::size_t stride =
      std::max<std::size_t>(1, n / std::max<std::size_t>(1, 4 * static_cast<std::size_t>(hi.x - lo.x)));
  std::vector<ImVec2> points;
  for (std::size_t i = 0; i < n; i += stride) {
    if (std::isfinite(curve.x[i]) && std::isfinite(curve.y[i])) points.push_back(at(i));
  }
  if (n > 0 && (n - 1) % stride != 0) points.push_back(at(n - 1));
  list->PushClipRect(lo, hi, true);
  list->AddPolyline(points.data(), static_cast<int>(points.size()), kCurveColor, 0, 1.5f);
  if (const auto m = marker_point(curve)) list->AddCircleFilled(at(*m), 4.0f, kMarkerColor);
  list->PopClipRect();
}

void draw_curve_panel(const Curve& curve, const PixelRect& r) {
  begin_panel(curve.title.empty() ? "Curve" : curve.title.c_str(), r);
  const AxisRange xr = axis_range(curve.x), yr = axis_range(curve.y);
  const SiScale xs = si_scale(std::max(std::fabs(xr.lo), std::fabs(xr.hi)), curve.x_unit);
  const SiScale ys = si_scale(std::max(std::fabs(yr.lo), std::fabs(yr.hi)), curve.y_unit);
  ImGui::Text("%s up to %s", label_with_unit(curve.y_label, ys, curve.y_unit).c_str(),
              format_scaled(yr.hi, ys, "", 4).c_str());
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 hi(lo.x + avail.x, lo.y + std::max(20.0f, avail.y - 2 * line));
  plot_curve(curve, lo, hi);
  ImGui::SetCursorScreenPos(ImVec2(lo.x, hi.y + 4));
  ImGui::Text("%s from %s to %s", label_with_unit(curve.x_label, xs, curve.x_unit).c_str(),
              format_scaled(xr.lo, xs, "", 4).c_str(), format_scaled(xr.hi, xs, "", 4).c_str());
  if (const auto m = marker_point(curve)) {
    ImGui::TextColored(ImColor(kMarkerColor), "now: %s, %s",
                       format_scaled(curve.x[*m], xs, curve.x_unit, 4).c_str(),
                       format_scaled(curve.y[*m], ys, curve.y_unit, 4).c_str());
  }
  ImGui::End();
}

void draw_parameter_panel(const std::vector<Parameter>& parameters, const PixelRect& r) {
  begin_panel("Parameters", r);
  for (const Parameter& p : parameters) {
    ImGui::Text("%s = %s", p.name.c_str(), p.value.c_str());
  }
  ImGui::End();
}

void draw_message_line(const Overlay& o, const PixelRect& r) {
  begin_panel("##message", r, ImGuiWindowFlags_NoTitleBar);
  ImGui::TextColored(ImColor(o.message_is_error ? kErrorColor : kStatusColor), "%s",
                     o.message.c_str());
  ImGui::End();
}

}  // namespace

void draw_view_labels(const View& view) {
  ImDrawList* list = ImGui::GetBackgroundDrawList();
  draw_annotations(list, view);
  if (!view.color_bar.shown) return;
  if (view.kind == FieldKind::scalar) {
    draw_scalar_bar(list, view);
  } else {
    draw_legend(list, view);
  }
}

void draw_overlay(const Overlay& overlay, const FrameLayout& layout) {
  const PixelRect& panel = layout.overlay_panel;
  const float line = ImGui::GetTextLineHeightWithSpacing();
  // title bar + five lines + padding
  const int run_height = static_cast<int>(std::ceil(7 * line + 12));
  const int curve_height = std::max(120, (panel.height - run_height) * 11 / 20);
  const int parameter_height = panel.height - run_height - curve_height;
  draw_run_panel(overlay, {panel.x, panel.y, panel.width, run_height});
  draw_curve_panel(overlay.curve, {panel.x, panel.y + run_height, panel.width, curve_height});
  draw_parameter_panel(overlay.parameters, {panel.x, panel.y + run_height + curve_height,
                                            panel.width, std::max(parameter_height, 40)});
  draw_message_line(overlay, layout.message_line);
}

}  // namespace rockfrac::render::detail
