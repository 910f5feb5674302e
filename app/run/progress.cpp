#include "app/run/progress.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "engine/format.h"
#include "render/format.h"

namespace rockfrac::app {

namespace {

// Value with an SI prefix (ASCII: "u" for micro) and 4 significant digits: "123.4 us",
// "9.812 MPa"; the prefix as the labels choose it (render/format.h si_scale).
std::string prefixed(double v, const char* unit) {
  const render::SiScale scale = render::si_scale(std::fabs(v), unit);
  const std::string letter = scale.letter ? std::string(1, scale.letter) : "";
  return format_significant(v / scale.factor, 4) + " " + letter + unit;
}

}  // namespace

std::string format_duration(double seconds) {
  if (!(seconds >= 0) || !std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh %02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(buffer, sizeof buffer, "%ldm %02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%lds", s);
  return buffer;
}

ProgressLine::ProgressLine(std::ostream& out, bool terminal, std::string name)
    : out_(out), terminal_(terminal), name_(std::move(name)) {}

std::string ProgressLine::text(const ProgressSample& p) const {
  std::string line = name_ + "  t = " + prefixed(p.time, "s");
  if (p.expected_end > 0)
    line += " (" + format_fixed(100.0 * std::min(1.0, p.time / p.expected_end), 0) + "%)";
  line += "  frame " + std::to_string(p.frame);
  if (p.steps_per_second > 0) line += "  " + format_fixed(p.steps_per_second, 0) + " steps/s";
  if (p.eta_seconds >= 0)
    line += (p.may_end_earlier ? "  ETA <= " : "  ETA ") + format_duration(p.eta_seconds);
  if (p.peak_stress > 0) line += "  peak " + prefixed(p.peak_stress, "Pa");
  return line;
}

void ProgressLine::update(const ProgressSample& p) {
  const std::string line = text(p);
  if (terminal_) {
    std::string padded = line;
    if (padded.size() < last_width_) padded.append(last_width_ - padded.size(), ' ');
    out_ << "\r" << padded << std::flush;
    last_width_ = line.size();
    line_open_ = true;
    return;
  }
  const bool known = p.expected_end > 0;
  const int decile = known ? static_cast<int>(std::floor(10.0 * p.time / p.expected_end + 1e-9))
                           : static_cast<int>(p.frame / 10);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  out_ << line << "\n" << std::flush;
}

void ProgressLine::note(const std::string& message) {
  finish();
  out_ << message << "\n" << std::flush;
}

void ProgressLine::finish() {
  if (line_open_) out_ << "\n" << std::flush;
  line_open_ = false;
  last_width_ = 0;
}

}  // namespace rockfrac::app
