// `rockfrac sweep SWEEP [--out DIR] [--jobs N]`: every run of a sweep plan (app/config/sweep.h) as a
// child `rockfrac run` process, then the strengths table of all of them.
//
// Run r goes to DIR/<r.name>/ with its resolved configuration in scenario.toml (so a run can
// be repeated or resumed on its own) and the child's output in log.txt. Up to --jobs runs go
// at once, the longest first (app/study/sweep_slots.h run_cost); with more than one the cores
// are divided among them (threads_per_run), because OpenMP threads of concurrent runs would
// only compete. Running the sweep again skips runs whose summary.json is complete for the same
// configuration and resumes runs that left a checkpoint (decided under each folder's lock).
// Under an MPI launcher (`mpirun -np R rockfrac sweep ...`, srun) the runs go to the ranks
// instead (app/study/sweep_mpi.h), in the same folders and with the same results.
//
// Ctrl-C (SIGINT/SIGTERM) is forwarded to the running children, which checkpoint and stop;
// the sweep then writes the table of what is done and exits 130. A sweep that dies without
// forwarding (SIGKILL) takes its runs with it: they get SIGTERM from the kernel and checkpoint.
//
// DIR/strengths.csv and DIR/strengths.md have one row per run (app/study/strengths_table.h:
// run, the varied keys, the strain rate, peak force, strength, time of the peak, first crack
// time and its fraction of the peak force, mean pressure at the peak, fragment count, status
// and stop reason).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/cli/requests.h"
#include "app/run/run_summary.h"
#include "app/study/strengths_table.h"

namespace rockfrac::app {

struct SweepEnvironment {
  std::filesystem::path executable;  // the rockfrac binary the runs are started with
  std::ostream* out = nullptr;
  std::ostream* err = nullptr;
};

int run_sweep(const SweepRequest& request, const SweepEnvironment& env);

}  // namespace rockfrac::app
