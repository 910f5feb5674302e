// Hot reload (--watch) driven in-process: the test edits the scenario file between frames
// (from LoopIo::on_frame) and the loop's FileWatcher sees the edit at the next frame. The
// modification time is set explicitly for every edit, so no sleeps are needed.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "app/run/run_loop.h"
#include "tests/app/support/run_test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

// Replaces the line of `text` that starts with `key = ` (dump_config writes one per key).
std::string with_line(std::string text, const std::string& section, const std::string& key,
                      const std::string& value) {
  const std::size_t in_section = text.find("[" + section + "]\n");
  const std::size_t at = text.find("\n" + key + " = ", in_section);
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, key + " = " + value);
}

struct FrameRecord {
  std::int64_t frames = 0;
  int particles = 0;
  double platen_speed = 0, av_alpha = 0, time = 0, nominal_length = 0;
  std::string message;
  bool message_is_error = false;
};

class HotReload : public ::testing::Test {
 protected:
  // The edits happen when this many frames are written; each bumps the mtime by a second.
  void edit_at(std::int64_t frames, std::string text) {
    edits_.push_back({frames, std::move(text)});
  }

  int run_watched() {
    RunRequest request;
    request.scenario_file = file_;
    request.scenario = load_scenario(file_);
    request.out_dir = dir_.path() / "run";
    request.watch = true;
    request.render = false;
    FileWatcher watcher(file_, {}, request.scenario.files);
    LoopIo io;
    io.out = &out_;
    io.err = &err_;
    io.watcher = &watcher;
    io.on_frame = [&](const RunLoop& loop) {
      records_.push_back({loop.frames_written(), loop.model().particle_count,
                          loop.model().platens.speed, loop.model().solver.av_alpha,
                          loop.state().time, loop.model().nominal_length, loop.message(),
                          loop.message_is_error()});
      if (next_edit_ < edits_.size() && edits_[next_edit_].first == loop.frames_written()) {
        dir_.write("watched.toml", edits_[next_edit_].second);
        fs::last_write_time(file_, start_time_ + std::chrono::seconds(++bumps_));
        ++next_edit_;
      }
    };
    RunLoop loop(request, io);
    return loop.run();
  }

  ScratchDir dir_;
  fs::path file_;
  std::string text_;
  fs::file_time_type start_time_;
  std::vector<std::pair<std::int64_t, std::string>> edits_;
  std::size_t next_edit_ = 0;
  int bumps_ = 0;
  std::vector<FrameRecord> records_;
  std::ostringstream out_, err_;

  void SetUp() override {
    file_ = test::write_resolved_scenario(
        dir_, "watched.toml", "brazilian_fast",
        {"stop.nominal_strain=8e-4", "output.frame_strain_interval=1e-4", "run.threads=1"});
    text_ = test::read_text(file_);
    start_time_ = fs::last_write_time(file_);
  }
};

TEST_F(HotReload, LiveEditsApplyAtTheNextFrameInvalidOnesAreReportedRestartsRebuild) {
  // after frame 2: the strain rate doubles and the viscosity halves (live keys)
  const std::string live = with_line(with_line(text_, "loading", "strain_rate", "\"20 /s\""),
                                     "solver", "av_alpha", "0.5");
  edit_at(3, live);
  // after frame 4: an invalid value; the run must go on with the live settings
  edit_at(5, with_line(live, "solver", "av_alpha", "99.0"));
  // after frame 5: a restart key, the lattice spacing (1 mm -> 1.25 mm: 40 x 80 lattice)
  edit_at(6, with_line(live, "lattice", "spacing", "\"1.25 mm\""));
  const int code = run_watched();
  EXPECT_EQ(code, exit_ok) << err_.str();
  ASSERT_GE(records_.size(), 10u);

  // records_[k] is the state after k + 1 frames were written (frame 0 is the initial state)
  const FrameRecord& before = records_[2];
  const FrameRecord& after = records_[3];
  // v0 = rate L / 2 (docs/engine.md §5.2): exactly platen_speed_for_rate's value at each rate
  LoadingConfig loading;
  loading.strain_rate = 10.0;
  EXPECT_EQ(before.platen_speed, platen_speed_for_rate(loading, before.nominal_length));
  loading.strain_rate = 20.0;
  EXPECT_EQ(after.platen_speed, platen_speed_for_rate(loading, after.nominal_length));
  EXPECT_EQ(before.av_alpha, 1.0);
  EXPECT_EQ(after.av_alpha, 0.5);
  EXPECT_NE(after.message.find("loading.strain_rate 10 /s -> 20 /s"), std::string::npos)
      << after.message;
  EXPECT_FALSE(after.message_is_error);

  // the invalid edit: reported on stderr with file, line and key, shown in the message line,
  // and the frames go on with the previous settings
  const FrameRecord& invalid = records_[5];
  EXPECT_TRUE(invalid.message_is_error);
  EXPECT_NE(invalid.message.find("solver.av_alpha = 99"), std::string::npos) << invalid.message;
  EXPECT_NE(err_.str().find("watched.toml:"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("solver.av_alpha = 99: out of range"), std::string::npos);
  EXPECT_EQ(invalid.av_alpha, 0.5);
  EXPECT_GT(invalid.time, records_[4].time);
  EXPECT_EQ(invalid.frames, records_[4].frames + 1);

  // the restart: a new Model (40 x 80 lattice: fewer particles), time back to zero and frame
  // 0 written again before the first frame of the new run; the replaced run's outputs are
  // kept in previous/
  const FrameRecord& restarted = records_[6];
  EXPECT_EQ(records_[5].particles, 1976);
  EXPECT_LT(restarted.particles, 1976);
  EXPECT_GT(restarted.particles, 1000);
  EXPECT_EQ(restarted.frames, 2);
  EXPECT_GT(restarted.time, 0.0);
  EXPECT_LT(restarted.time, records_[5].time);
  EXPECT_NE(restarted.message.find("restarted: lattice.spacing 1 mm -> 1.25 mm"), std::string::npos)
      << restarted.message;
  EXPECT_TRUE(fs::exists(dir_.path() / "run" / "previous" / "curves.csv"));
  // the rate edit is live in the new run too
  EXPECT_EQ(records_.back().platen_speed,
            platen_speed_for_rate(loading, records_.back().nominal_length));
}

// The closure rate of the platens follows the live strain rate: rows of curves.csv after the
// edit advance twice as far per step as rows before it. At 10 /s the ramp ends at t0 = 0.1
// eps_ref / rate = 20 us and a frame is 10 us, so frame 3 (20..30 us) runs at full speed;
// the edit after it applies from frame 4 (from 30 us, at 20 /s).
TEST_F(HotReload, StrainRateEditChangesTheNextRows) {
  edit_at(4, with_line(text_, "loading", "strain_rate", "\"20 /s\""));
  ASSERT_EQ(run_watched(), exit_ok) << err_.str();
  const auto rows = test::read_csv(dir_.path() / "run" / "curves.csv");
  // closure advance per step, 2 v0 dt, between consecutive rows inside a time window [s]
  auto closure_per_step = [&](double from, double to) {
    for (std::size_t r = 1; r + 1 < rows.size(); ++r) {
      const double t0 = std::stod(rows[r][0]), t1 = std::stod(rows[r + 1][0]);
      if (t0 > from && t1 < to)
        return (std::stod(rows[r + 1][1]) - std::stod(rows[r][1])) /
               (std::stod(rows[r + 1][10]) - std::stod(rows[r][10]));
    }
    ADD_FAILURE() << "no rows between " << from << " and " << to << " s";
    return 0.0;
  };
  const double before = closure_per_step(21e-6, 29e-6);
  const double after = closure_per_step(31e-6, 34e-6);
  // v0 doubles with the rate (1e-9: both are differences of running sums of 2 v dt)
  EXPECT_NEAR(after / before, 2.0, 1e-9);
}

}  // namespace
}  // namespace rockfrac::app
