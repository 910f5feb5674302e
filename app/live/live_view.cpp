// The run panel, live.json / live.png and the hand-over to the server (app/live/live_view.h).
#include "app/live/live_view.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "app/config/config_schema.h"
#include "app/config/scenario_config.h"
#include "app/run/frame_schedule.h"
#include "app/sys/atomic_file.h"

namespace rockfrac::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The PNG writer holds at most 4 queued images plus the one it encodes (render/frame_writer.h);
// with one field that is 5 frames, so a look-back of 8 frames always reaches a finished one
// unless none is finished yet.
constexpr std::int64_t frame_lookback = 8;

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

// null for values that JSON cannot hold (NaN, infinity).
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json parameters_of(const ScenarioConfig& config) {
  json list = json::array();
  for (const Param& p : schema())
    list.push_back({{"key", p.key},
                    {"value", format_plain_value(p, p.get(config))},
                    {"reload", std::string(reload_name(p.reload))}});
  return list;
}

json diagnostic_json(const Diagnostic& d) {
  return {{"file", d.file}, {"line", d.position.line}, {"column", d.position.column},
          {"key", d.key},   {"message", d.message},    {"text", d.format()}};
}

json reload_json(const ReloadResult& r, const std::string& seen_utc) {
  if (r.sequence == 0) return nullptr;
  json changes = json::array();
  for (const ConfigChange& c : r.changes)
    changes.push_back({{"key", c.key},
                       {"before", c.before},
                       {"after", c.after},
                       {"reload", std::string(reload_name(c.reload))}});
  json errors = json::array();
  for (const Diagnostic& d : r.errors) errors.push_back(diagnostic_json(d));
  return {{"sequence", r.sequence}, {"frame", r.frame},     {"time_s", r.time},
          {"seen_utc", seen_utc},   {"outcome", r.outcome}, {"changes", changes},
          {"errors", errors},       {"error", r.error}};
}

json peak_json(const TrackerState& t) {
  if (t.peak.step < 0) return nullptr;
  return {{"stress_Pa", t.peak.stress},
          {"force_N_per_m", t.peak.force},
          {"time_s", t.peak.time},
          {"nominal_strain", t.peak.nominal_strain},
          {"step", t.peak.step}};
}

json first_crack_json(const TrackerState& t) {
  if (!t.first_crack.found) return nullptr;
  return {{"time_s", t.first_crack.time},
          {"nominal_strain", t.first_crack.nominal_strain},
          {"particles", t.first_crack.particles},
          {"fraction_of_peak", number(first_crack_fraction_of_peak(t))}};
}

json frames_json(const std::vector<LiveFrame>& frames) {
  json list = json::array();
  for (const LiveFrame& f : frames)
    list.push_back({{"field", f.field}, {"frame", f.frame < 0 ? json(nullptr) : json(f.frame)}});
  return list;
}

// live.png: a hard link to the newest frame of the first field (no copy), a copy where the
// file system has no links. Best effort: a frame moved away meanwhile (a restart) is skipped.
void point_live_png(const RunLoop& loop, const std::vector<LiveFrame>& frames) {
  if (frames.empty() || frames.front().frame < 0) return;
  const fs::path source = frame_path(loop.run_dir(), frames.front().field, frames.front().frame);
  const fs::path target = loop.run_dir() / "live.png";
  const fs::path temporary = temporary_path(target);
  std::error_code ec;
  // Already that frame: renaming a link over another link to the same file does nothing
  // (POSIX rename) and would leave the temporary behind.
  if (fs::equivalent(source, target, ec)) return;
  fs::remove(temporary, ec);
  fs::create_hard_link(source, temporary, ec);
  if (ec) fs::copy_file(source, temporary, fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(temporary, target, ec);
  fs::remove(temporary, ec);
}

}  // namespace

// ---------------------------------------------------------------- LiveChannel

void LiveChannel::publish(std::shared_ptr<const LivePanel> panel,
                          std::vector<CurvePoint> new_points, bool restart) {
  std::lock_guard lock(mutex_);
  panel_ = std::move(panel);
  if (restart) {
    curve_.clear();
    ++generation_;
  }
  curve_.insert(curve_.end(), new_points.begin(), new_points.end());
}

std::shared_ptr<const LivePanel> LiveChannel::panel() const {
  std::lock_guard lock(mutex_);
  return panel_;
}

CurveSlice LiveChannel::curve_from(std::size_t from, std::size_t limit) const {
  std::lock_guard lock(mutex_);
  CurveSlice slice;
  slice.generation = generation_;
  slice.total = curve_.size();
  slice.from = std::min(from, curve_.size());
  const std::size_t end = slice.from + std::min(limit, curve_.size() - slice.from);
  slice.points.assign(curve_.begin() + static_cast<std::ptrdiff_t>(slice.from),
                      curve_.begin() + static_cast<std::ptrdiff_t>(end));
  return slice;
}

// ---------------------------------------------------------------- LiveView

std::vector<LiveFrame> newest_frames_on_disk(const RunLoop& loop) {
  std::vector<LiveFrame> frames;
  const std::int64_t last = loop.frames_written() - 1;
  for (const RenderField field : loop.config().output.fields) {
    LiveFrame f{std::string(render_field_name(field)), -1};
    std::error_code ec;
    for (std::int64_t n = last; n >= 0 && n > last - frame_lookback; --n)
      if (fs::exists(frame_path(loop.run_dir(), f.field, n), ec)) {
        f.frame = n;
        break;
      }
    frames.push_back(f);
  }
  return frames;
}

void replace_file(const fs::path& path, std::string_view bytes) {
  const fs::path temporary = temporary_path(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw OutputError("cannot write " + temporary.string());
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw OutputError("cannot replace " + path.string() + ": " + ec.message());
  }
}

LiveView::LiveView(std::shared_ptr<LiveChannel> channel, std::string url,
                   std::function<double()> wall_clock)
    : channel_(std::move(channel)),
      url_(std::move(url)),
      wall_clock_(wall_clock ? std::move(wall_clock) : steady_seconds) {}

void LiveView::on_frame(const RunLoop& loop) {
  started_ = true;
  update(loop, "running");
}

void LiveView::finish(const RunLoop& loop, int exit_code) {
  if (!started_) return;  // the loop refused to start: there is no run to show
  update(loop, exit_code == exit_ok            ? "complete"
               : exit_code == exit_interrupted ? "interrupted"
                                               : "failed");
}

void LiveView::note_reload(const RunLoop& loop) {
  const ReloadResult& r = loop.last_reload();
  if (r.sequence == reload_seen_ && !parameters_json_.empty()) return;
  if (r.sequence != reload_seen_) reload_seen_utc_ = utc_now();
  reload_seen_ = r.sequence;
  parameters_json_ = parameters_of(loop.config()).dump();
}

// The rows appended since the last frame; all of them again after a restart (the loop
// began a new curve: fewer rows than published, or a reload that restarted).
std::vector<CurvePoint> LiveView::new_curve_points(const RunLoop& loop, bool& restart) {
  const std::vector<CurveRow>& rows = loop.curves();
  restart = rows.size() < curve_published_ || (loop.last_reload().sequence != reload_seen_ &&
                                               loop.last_reload().outcome == "restarted");
  if (restart) {
    curve_published_ = 0;
    ++curve_generation_;
  }
  std::vector<CurvePoint> points;
  for (std::size_t i = curve_published_; i < rows.size(); ++i)
    points.push_back(
        {rows[i].nominal_strain, rows[i].force_top, rows[i].force_bottom, rows[i].force_average});
  curve_published_ = rows.size();
  return points;
}

void LiveView::update(const RunLoop& loop, const std::string& status) {
  bool restart = false;
  std::vector<CurvePoint> points = new_curve_points(loop, restart);
  note_reload(loop);
  const State& s = loop.state();
  const double now = wall_clock_();
  if (step_first_ < 0 || restart) {
    wall_first_ = now;
    step_first_ = s.step;
    time_first_ = s.time;
  }
  const double elapsed = now - wall_first_;
  const double steps = static_cast<double>(s.step - step_first_);
  const double expected_end = expected_end_time(loop.config(), loop.model());
  json rate = nullptr, eta = nullptr;
  if (elapsed > 0 && steps > 0) {
    rate = loop.model().particle_count * steps / elapsed;
    if (expected_end > s.time && s.time > time_first_)
      eta = (expected_end - s.time) / (s.time - time_first_) * elapsed;
  }
  auto panel = std::make_shared<LivePanel>();
  panel->run_dir = loop.run_dir();
  panel->frames = newest_frames_on_disk(loop);
  const ScenarioConfig& c = loop.config();
  const CurveRow* last_row = loop.curves().empty() ? nullptr : &loop.curves().back();
  json j = {{"status", status},
            {"url", url_.empty() ? json(nullptr) : json(url_)},
            {"run_dir", loop.run_dir().string()},
            {"scenario", c.scenario.name},
            {"description", c.scenario.description},
            {"strain_rate_per_s", c.simulation.loading.strain_rate},
            {"time_s", s.time},
            {"step", s.step},
            {"frame", loop.frames_written() - 1},
            {"particles", loop.model().particle_count},
            {"nominal_strain", last_row ? json(last_row->nominal_strain) : json(nullptr)},
            {"force_average_N_per_m", last_row ? json(last_row->force_average) : json(nullptr)},
            {"stress_average_Pa", last_row ? json(last_row->stress_average) : json(nullptr)},
            {"particle_steps_per_s", rate},
            {"eta_s", eta},
            {"expected_end_s", expected_end > 0 ? json(expected_end) : json(nullptr)},
            {"stop", stop_reason_name(loop.tracker().stop)},
            {"peak", peak_json(loop.tracker())},
            {"first_crack", first_crack_json(loop.tracker())},
            {"message", {{"text", loop.message()}, {"error", loop.message_is_error()}}},
            {"reload", reload_json(loop.last_reload(), reload_seen_utc_)},
            {"frames", frames_json(panel->frames)},
            {"curve", {{"rows", curve_published_}, {"generation", curve_generation_}}}};
  // The parameters change only on a reload: their text is made then and spliced in.
  panel->json = j.dump();
  panel->json.insert(panel->json.size() - 1, ",\"parameters\":" + parameters_json_);
  // The server first, then live.png, then live.json: once live.json names the server or a
  // frame, both answer.
  if (channel_) channel_->publish(panel, std::move(points), restart);
  point_live_png(loop, panel->frames);
  try {
    replace_file(loop.run_dir() / "live.json", panel->json);
  } catch (const OutputError&) {
    // live.json is a view; the run's own outputs report a full disk.
  }
}

}  // namespace rockfrac::app
