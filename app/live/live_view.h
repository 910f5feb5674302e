// The live view of a run (issue 16, docs/usage.md "Watching a run live"): after every frame
// the game loop's observer (LoopIo::on_frame) builds the run panel (live.json: scenario,
// rate, time, strain, step, particle-steps/s, ETA, peak, first crack, the parameters with
// their live/restart class, the last hot-reload result) and points live.png at the newest
// frame on disk. Both files in the run folder are replaced atomically at every frame.
//
// With --serve the same panel and the platen-force curve go to a LiveChannel, which the
// web server's threads read (app/live/live_server.h). The main thread only swaps a pointer and
// appends the frame's new curve points under the channel's mutex; a slow or vanished client
// holds no lock and never waits the solver or the PNG writer.
//
// Nothing here changes the run: the observer reads the loop's state through const accessors.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "app/run/run_loop.h"

namespace rockfrac::app {

// One curve row as the page draws it: platen forces against nominal strain.
struct CurvePoint {
  double nominal_strain = 0.0;  // [-]
  double force_top = 0.0;       // [N/m], compressive positive
  double force_bottom = 0.0;    // [N/m]
  double force_average = 0.0;   // [N/m]
};

// The newest frame of one field that is complete on disk (the PNG writer renames each frame
// into place, so a file that exists is whole).
struct LiveFrame {
  std::string field;        // "damage"
  std::int64_t frame = -1;  // -1: none on disk yet
};

// What the server shows of the run at one moment.
struct LivePanel {
  std::string json;  // live.json
  std::filesystem::path run_dir;
  std::vector<LiveFrame> frames;
};

// Curve points from some index on.
struct CurveSlice {
  int generation = 0;     // changes when a restart begins a new curve
  std::size_t from = 0;   // index of points[0]
  std::size_t total = 0;  // points published so far
  std::vector<CurvePoint> points;
};

// The hand-over between the loop's thread (publish) and the server's threads (the rest).
class LiveChannel {
 public:
  // A new panel, and the curve points appended since the last call (`restart`: the curve
  // begins again with these).
  void publish(std::shared_ptr<const LivePanel> panel, std::vector<CurvePoint> new_points,
               bool restart);
  std::shared_ptr<const LivePanel> panel() const;
  // At most `limit` points from index `from` (of the current generation).
  CurveSlice curve_from(std::size_t from, std::size_t limit) const;

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const LivePanel> panel_;
  std::vector<CurvePoint> curve_;
  int generation_ = 0;
};

// The observer: hand on_frame to LoopIo::on_frame, call finish after RunLoop::run.
class LiveView {
 public:
  // channel: where a server reads the panel (null without --serve); url: the server's
  // address, written into live.json ("" without --serve).
  explicit LiveView(std::shared_ptr<LiveChannel> channel = nullptr, std::string url = "",
                    std::function<double()> wall_clock = {});

  void on_frame(const RunLoop& loop);
  // The last panel, with every frame flushed to disk and the run's status from its exit
  // code (0 complete, 130 interrupted, else failed).
  void finish(const RunLoop& loop, int exit_code);

 private:
  void update(const RunLoop& loop, const std::string& status);
  std::vector<CurvePoint> new_curve_points(const RunLoop& loop, bool& restart);
  void note_reload(const RunLoop& loop);

  std::shared_ptr<LiveChannel> channel_;
  std::string url_;
  std::function<double()> wall_clock_;
  bool started_ = false;  // on_frame was called: the loop has a model and a state
  // the rate baseline: wall time and step of the first frame seen (of this run or restart)
  double wall_first_ = 0.0;
  std::int64_t step_first_ = -1;
  double time_first_ = 0.0;
  std::size_t curve_published_ = 0;
  int curve_generation_ = 0;  // as LiveChannel's: +1 per restart
  int reload_seen_ = 0;
  std::string reload_seen_utc_;  // wall-clock time the observer first saw the last reload
  std::string parameters_json_;  // cached until the next reload
};

// The newest frame of every rendered field complete on disk, looking back from the frame
// just written over the frames the PNG writer may still hold.
std::vector<LiveFrame> newest_frames_on_disk(const RunLoop& loop);

// Writes bytes to a temporary sibling and renames it over path (no fsync: live files are a
// view, remade at every frame, not a result). Throws OutputError naming the path.
void replace_file(const std::filesystem::path& path, std::string_view bytes);

}  // namespace rockfrac::app
