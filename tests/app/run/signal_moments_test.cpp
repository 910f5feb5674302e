// SIGINT and SIGTERM at random moments of a small run of the real executable, the
// animation encoding included: exit 130 each time (or 0 for a signal that came while the
// process was already exiting, its files final), every file complete (no temporary, the
// frames and curve rows the checkpoint claims, every animation decodable), and --resume ends
// bit for bit in the uninterrupted run's state (summary.json state_hash).
//
// ROCKFRAC_SIGNAL_MOMENTS moments: 20 in app_signal_moments_test (label long, ~2 min on a
// shared 2-core machine), 4 in the default suite. Every other moment (SIGINT, SIGTERM
// alternating) is taken from the start of the run, the others from the end of the steps
// (the final checkpoint.bin appears: the scenario writes no other), when what remains of the
// animations' encoding (streamed while the run goes, app/run/animation_stream.h) is finished. The moments come from a fixed seed, so a failure repeats.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "app/cli/cli.h"
#include "app/run/checkpoint.h"
#include "app/run/run_loop.h"
#include "render/png_io.h"
#include "tests/app/support/run_test_support.h"

#ifndef ROCKFRAC_SIGNAL_MOMENTS
#define ROCKFRAC_SIGNAL_MOMENTS 4
#endif
#ifndef ROCKFRAC_SIGNAL_MOMENTS_SUITE  // the two targets' tests need distinct ctest names
#define ROCKFRAC_SIGNAL_MOMENTS_SUITE SignalMoments
#endif

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

pid_t start_rockfrac(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  freopen(log.c_str(), "w", stdout);
  freopen(log.c_str(), "a", stderr);
  std::vector<char*> argv = {const_cast<char*>("rockfrac")};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(ROCKFRAC_EXECUTABLE, argv.data());
  _exit(127);
}

// Waits until `ready` holds or the child exits; false when it exited (status set).
template <class Ready>
bool wait_while_running(pid_t pid, int& status, Ready ready) {
  while (!ready()) {
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

bool decodes(const fs::path& animation) {
  const std::string command = "ffprobe -v error -show_entries stream=nb_frames -of csv=p=0 " +
                              test::shell_quote(animation.string()) + " > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

// Everything in the folder of an interrupted run is whole.
void expect_complete_files(const fs::path& run, const std::string& context) {
  SCOPED_TRACE(context);
  EXPECT_TRUE(test::temporary_files(run).empty());
  const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
  const RunCheckpoint ck = read_checkpoint(run / "checkpoint.bin");
  EXPECT_EQ(summary["checkpoint_frame"], ck.next_frame);
  for (const char* field : {"damage", "syy"}) {
    for (std::int64_t k = 0; k < ck.next_frame; ++k)
      EXPECT_EQ(render::read_png(frame_path(run, field, k).string()).width, 256);
    EXPECT_FALSE(fs::exists(frame_path(run, field, ck.next_frame)));
  }
  const auto rows = test::read_csv(run / "curves.csv");
  EXPECT_EQ(rows.size(), ck.curves.size() + 1);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  for (const char* animation : {"animation.mp4", "animation.gif", "animation_syy.mp4"})
    if (fs::exists(run / animation)) {
      EXPECT_TRUE(decodes(run / animation)) << animation;
    }
}

struct Reference {
  std::string state_hash;
  double run_seconds = 0;     // start to exit
  double encode_seconds = 0;  // checkpoint.bin appearing to exit
};

Reference uninterrupted_run(const fs::path& scenario, const fs::path& run, const fs::path& log) {
  Reference r;
  const auto t0 = Clock::now();
  const pid_t pid = start_rockfrac({"run", scenario.string(), "--out", run.string()}, log);
  int status = 0;
  const bool running =
      wait_while_running(pid, status, [&] { return fs::exists(run / "checkpoint.bin"); });
  const double encoding_from = seconds_since(t0);
  if (running) waitpid(pid, &status, 0);
  r.run_seconds = seconds_since(t0);
  r.encode_seconds = r.run_seconds - encoding_from;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << test::read_text(log);
  r.state_hash =
      nlohmann::json::parse(test::read_text(run / "summary.json"))["state_hash"].get<std::string>();
  return r;
}

TEST(ROCKFRAC_SIGNAL_MOMENTS_SUITE, EveryMomentEndsWith130CompleteFilesAndAnExactResume) {
  if (std::system("ffmpeg -version > /dev/null 2>&1 && ffprobe -version > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ffmpeg and ffprobe are not installed: the encoding cannot be interrupted";
  ScratchDir dir;
  // the 2 mm disc (494 particles), 8 frames of two fields and three animations
  const fs::path scenario =
      test::write_resolved_scenario(dir, "small.toml", "brazilian_fast",
                                    {"lattice.spacing=2 mm", "stop.nominal_strain=1.2e-3",
                                     "output.checkpoint_every=0", "run.threads=1"});
  const Reference reference =
      uninterrupted_run(scenario, dir.path() / "straight", dir.path() / "straight.log");
  ASSERT_GT(reference.encode_seconds, 0.0);

  std::mt19937 random(13);
  for (int moment = 0; moment < ROCKFRAC_SIGNAL_MOMENTS; ++moment) {
    const int signal = moment % 2 == 0 ? SIGINT : SIGTERM;
    const bool in_encoding = moment % 4 >= 2;
    const double span = 0.9 * (in_encoding ? reference.encode_seconds : reference.run_seconds);
    double delay = std::uniform_real_distribution<double>(0.0, span)(random);
    const fs::path run = dir.path() / ("moment" + std::to_string(moment));
    const fs::path log = dir.path() / ("moment" + std::to_string(moment) + ".log");
    const std::string context = "moment " + std::to_string(moment) + ": signal " +
                                std::to_string(signal) + (in_encoding ? " in the encoding" : "") +
                                " after " + std::to_string(delay) + " s";
    int status = 0;
    bool signalled = false;
    fs::file_time_type signalled_at;  // on the clock of the files' times
    // a run slower than the reference may not have got there: try again earlier
    for (int attempt = 0; attempt < 6 && !signalled; ++attempt, delay /= 2) {
      fs::remove_all(run);
      const pid_t pid = start_rockfrac({"run", scenario.string(), "--out", run.string()}, log);
      if (in_encoding &&
          !wait_while_running(pid, status, [&] { return fs::exists(run / "checkpoint.bin"); }))
        continue;
      const auto t0 = Clock::now();
      if (!wait_while_running(pid, status, [&] { return seconds_since(t0) >= delay; })) continue;
      // it may have ended during the last sleep of the wait: a signal to its zombie would be
      // lost (exit 0), so such a run counts as ended before the signal too
      if (waitpid(pid, &status, WNOHANG) == pid) continue;
      signalled_at = fs::file_time_type::clock::now();
      kill(pid, signal);
      waitpid(pid, &status, 0);
      signalled = true;
    }
    ASSERT_TRUE(signalled) << context << ": the run always ended before the signal";
    ASSERT_TRUE(WIFEXITED(status)) << context << "\n" << test::read_text(log);
    expect_complete_files(run, context);

    const nlohmann::json summary = nlohmann::json::parse(test::read_text(run / "summary.json"));
    const bool told = test::read_text(log).find("interrupt after the run had ended complete") !=
                      std::string::npos;
    if (WEXITSTATUS(status) == 0) {
      // Only a signal that came once every file was final may end 0: the process was then
      // past its last poll, in its exit (threads ending, then the kernel's exit_group, some
      // 10 ms here), where no code can see a signal any more. One that came before the
      // summary's last write was lost: a bug. (File times tick coarsely, a few ms.)
      EXPECT_EQ(summary["status"], "complete") << context;
      EXPECT_GT(signalled_at, fs::last_write_time(run / "summary.json"))
          << context << ": the signal came before the summary was final, and the run ended 0";
      EXPECT_FALSE(told) << context;
    } else if (summary["status"] == "complete") {  // the signal came after the last file
      EXPECT_EQ(WEXITSTATUS(status), 130) << context << "\n" << test::read_text(log);
      EXPECT_TRUE(told) << context;
    } else {
      EXPECT_EQ(WEXITSTATUS(status), 130) << context << "\n" << test::read_text(log);
      EXPECT_EQ(summary["status"], "interrupted") << context;
      const test::ExeResult resumed =
          test::run_executable({"run", scenario.string(), "--resume", run.string()}, dir.path());
      ASSERT_EQ(resumed.code, 0) << context << "\n" << resumed.err;
    }
    const nlohmann::json final_summary =
        nlohmann::json::parse(test::read_text(run / "summary.json"));
    EXPECT_EQ(final_summary["status"], "complete") << context;
    EXPECT_EQ(final_summary["state_hash"], reference.state_hash) << context;
    for (const char* animation : {"animation.mp4", "animation.gif", "animation_syy.mp4"})
      EXPECT_TRUE(decodes(run / animation)) << context << ": " << animation;
    EXPECT_TRUE(test::temporary_files(run).empty()) << context;
    fs::remove_all(run);  // the scratch folder stays small
  }
}

}  // namespace
}  // namespace rockfrac::app
