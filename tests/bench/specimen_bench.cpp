// Benchmark: generating N1 with its polycrystal and cutting the disc and the block from it
// (docs/specimen.md §1-§7). Target: under 1 s per specimen on the 2-core development machine.
//
//   rockfrac_bench_specimen [runs=9] [seed=20140808]
//
// Prints every run's wall time, the median, and the stage times of one extra run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/config.h"
#include "engine/specimen/assignment.h"
#include "engine/specimen/lattice.h"
#include "engine/specimen/seeds.h"
#include "engine/specimen/specimen.h"
#include "engine/specimen/specimen_io.h"
#include "engine/specimen/voronoi.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Cuts {
  rockfrac::Specimen n1, disc, block;
};

Cuts build_all(const rockfrac::SimulationConfig& config) {
  rockfrac::SampleConfig disc = config.sample, block = config.sample;
  disc.shape = rockfrac::SampleShape::disc;
  block.shape = rockfrac::SampleShape::block;
  Cuts cuts{rockfrac::build_n1_specimen(config), {}, {}};
  cuts.disc = rockfrac::cut_specimen(cuts.n1, config.lattice, disc);
  cuts.block = rockfrac::cut_specimen(cuts.n1, config.lattice, block);
  return cuts;
}

// Times of the geometric stages alone (seeds, cells, assignment), for the breakdown.
void print_stage_times(const rockfrac::SimulationConfig& config) {
  const rockfrac::Lattice lattice = rockfrac::n1_lattice(config.lattice);
  const rockfrac::Rectangle box = rockfrac::lattice_rectangle(lattice);
  auto start = Clock::now();
  const rockfrac::SeedPoints seeds = rockfrac::generate_seed_points(config.polycrystal, box);
  const double t_seeds = seconds_since(start);
  start = Clock::now();
  const auto cells = rockfrac::voronoi_cells_in_rectangle(seeds.points, box);
  const double t_cells = seconds_since(start);
  start = Clock::now();
  const auto assignment = rockfrac::assign_particles(lattice, seeds.points, cells);
  const double t_assign = seconds_since(start);
  std::printf("stages: seeds %.1f ms (%zu points, %lld trials), voronoi %.1f ms, assignment %.1f ms\n",
              1e3 * t_seeds, seeds.points.size(), static_cast<long long>(seeds.trials),
              1e3 * t_cells, 1e3 * t_assign);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  rockfrac::SimulationConfig config;
  if (argc > 2) config.polycrystal.seed = std::strtoull(argv[2], nullptr, 10);

  std::vector<double> times;
  Cuts last;
  for (int r = 0; r < runs; ++r) {
    const auto start = Clock::now();
    last = build_all(config);
    times.push_back(seconds_since(start));
    std::printf("run %d: %.1f ms\n", r, 1e3 * times.back());
  }
  std::printf("median of %d runs: %.1f ms (N1 %zu, disc %zu, block %zu particles, hash %016llx)\n",
              runs, 1e3 * rockfrac::median(times), last.n1.size(), last.disc.size(),
              last.block.size(), static_cast<unsigned long long>(rockfrac::specimen_hash(last.n1)));
  print_stage_times(config);
  return 0;
}
