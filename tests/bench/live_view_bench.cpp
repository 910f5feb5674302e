// What the live view's observer costs the game loop's thread (issue 16; docs/performance.md
// "Live view"): the scenario run in-process (app/run/run_loop.h) with LoopIo::on_frame timed,
// once writing live.json / live.png only (every run does) and once also publishing to the
// LiveChannel a --serve server reads, alternately. The observer is the only work --serve
// adds to the solver's thread; the server's own threads are measured by rockfrac_bench_serve.
//
//   OMP_WAIT_POLICY=passive rockfrac_bench_live_view [--rounds N] [SCENARIO]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include "app/config/scenario.h"
#include "app/live/live_view.h"
#include "app/run/run_loop.h"

namespace {

namespace fs = std::filesystem;
using namespace rockfrac::app;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Timing {
  double run = 0.0;       // wall time of RunLoop::run [s]
  double observer = 0.0;  // inside on_frame, summed [s]
  std::int64_t frames = 0;
};

Timing run_once(const fs::path& scenario, const fs::path& out, bool publish) {
  fs::remove_all(out);
  RunRequest request;
  request.scenario_file = scenario;
  request.scenario = load_scenario(scenario);
  request.out_dir = out;
  std::ostringstream sink;
  LoopIo io;
  io.out = &sink;
  io.err = &sink;
  LiveView live(publish ? std::make_shared<LiveChannel>() : nullptr);
  Timing t;
  io.on_frame = [&](const RunLoop& loop) {
    const auto t0 = Clock::now();
    live.on_frame(loop);
    t.observer += seconds_since(t0);
    ++t.frames;
  };
  RunLoop loop(request, io);
  const auto t0 = Clock::now();
  loop.run();
  t.run = seconds_since(t0);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 3;
  fs::path scenario = fs::path(ROCKFRAC_SOURCE_DIR) / "scenarios/fast/brazilian_fast.toml";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rounds" && i + 1 < argc)
      rounds = std::stoi(argv[++i]);
    else
      scenario = a;
  }
  const fs::path out =
      fs::temp_directory_path() / ("rockfrac_bench_live_" + std::to_string(getpid()));
  std::printf("%-22s %5s %8s %10s %14s %10s\n", "observer", "round", "frames", "run [s]",
              "observer [ms]", "share");
  for (int round = 0; round < rounds; ++round)
    for (const bool publish : {round % 2 == 0, round % 2 != 0}) {
      const Timing t = run_once(scenario, out, publish);
      std::printf("%-22s %5d %8lld %10.3f %14.3f %9.3f%%\n",
                  publish ? "live files + channel" : "live files", round + 1,
                  static_cast<long long>(t.frames), t.run, 1e3 * t.observer,
                  100.0 * t.observer / t.run);
    }
  fs::remove_all(out);
  return 0;
}
