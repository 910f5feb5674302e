// Benchmark: particle-steps per second of the elastic 12,281-particle Brazilian disc under
// platen loading, with 1 and 2 OpenMP threads (issue 2). Not a test: run it on a quiet
// machine and record the result in docs/performance.md.
//
//   ./build/tests/bench/rockfrac_bench_step [steps=2000] [repeats=5]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/model.h"
#include "engine/scratch.h"
#include "engine/step.h"

int main(int argc, char** argv) {
  using namespace rockfrac;
  const int steps = argc > 1 ? std::atoi(argv[1]) : 2000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  SimulationConfig c;
  c.polycrystal.enabled = false;
  c.sample.shape = SampleShape::disc;
  c.loading.test = LoadingTest::brazilian;
  c.loading.strain_rate = 10.0;
  const Model m = build_model(c, build_specimen(c));
  std::printf("elastic Brazilian disc, %d particles, %d steps per repeat, %d repeats\n",
              m.particle_count, steps, repeats);
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) {
      State s = initial_state(m);
      Scratch w = make_scratch(m);
      step(m, s, w);  // warm-up: thread pool, first touch
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < steps; ++k) step(m, s, w);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rates.push_back(m.particle_count * static_cast<double>(steps) / sec);
    }
    if (threads == 2) {  // where the time goes (last repeat), for docs/performance.md
      State s = initial_state(m);
      Scratch w = make_scratch(m);
      for (int k = 0; k < steps; ++k) step(m, s, w);
      double total = 0;
      for (double t : w.stage_seconds) total += t;
      for (int st = 0; st < static_cast<int>(Stage::count); ++st)
        std::printf("  %-14s %5.1f%%  %.3g us/step\n", stage_name(static_cast<Stage>(st)),
                    100 * w.stage_seconds[st] / total, 1e6 * w.stage_seconds[st] / steps);
    }
    std::sort(rates.begin(), rates.end());
    std::printf("threads %d: median %.3g particle-steps/s (min %.3g, max %.3g)\n", threads,
                rates[rates.size() / 2], rates.front(), rates.back());
  }
  return 0;
}
