// The runs of a sweep as the sweep runner (app/study/sweep_runner.h) schedules them: each run's
// folder and configuration, its estimated cost, the order they start in (longest first), and
// the slots that run them as child `rockfrac run` processes, on one machine or on each rank of
// an MPI job (app/study/sweep_mpi.h).
//
// A run is started under the lock of its folder (app/sys/process.h FolderLock, inherited by the
// child), and what it does is decided under that lock: a run whose summary.json is complete for
// the same configuration is done (the sweep skips it), a run with a checkpoint.bin resumes it,
// any other starts afresh. So a sweep started again after a kill (of the sweep, of one MPI
// rank, or of the whole job) continues every run where its last checkpoint left it.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/config/sweep.h"

namespace rockfrac::app {

struct PlannedRun {
  const SweepRun* run = nullptr;
  std::filesystem::path dir;
  ScenarioConfig config;  // as written to scenario.toml
  double cost = 0.0;      // run_cost(config): relative, for the order only
  int exit_code = -1;     // -1 until it has ended; 0 also for a run skipped as complete
};

// Relative cost of a run: particles x leap-frog steps, with the particles of the lattice
// (estimate_memory, exact) and the steps t_end c / (C h) (dt = C h / c_max, docs/engine.md,
// with c_max the same for every run of one material), t_end = eps_stop / eps_dot (the
// stop.nominal_strain cap; stop.end_time and stop.max_steps when shorter). The post-peak
// stops end most runs earlier, at a strain that depends on the rate much less than t_end.
double run_cost(const ScenarioConfig& config);

// Indices of `runs` with exit_code != 0, by decreasing cost (ties in plan order).
std::vector<std::size_t> longest_first(const std::vector<PlannedRun>& runs);

// Threads of each run when `slots` runs go at once on this process: the cores this process
// may use (sched_getaffinity) divided among them; an MPI launcher that bound each rank to its
// cores has already divided them, otherwise `ranks_here` ranks share them. 0 (the run's own
// setting) when one run goes alone.
int threads_per_run(int slots, int ranks_here);

// Whether this process was started by an MPI launcher as a rank of a job (mpirun's
// OMPI_COMM_WORLD_SIZE, or PMIX_RANK / PMI_RANK of srun), from the environment alone: a build
// without MPI refuses to run a sweep then, rather than run it N times into one folder.
bool launched_as_rank();

// Whether dir holds the complete result of this configuration (the thread count aside:
// results do not depend on it, and the sweep sets it).
bool already_done(const std::filesystem::path& dir, const ScenarioConfig& config);

// "done", "interrupted (checkpointed)", "failed with exit code N".
std::string outcome_text(int exit_code);

// Up to `size` runs at once as children of this process.
class RunSlots {
 public:
  RunSlots(std::filesystem::path executable, int size, std::ostream& out, std::ostream& err)
      : executable_(std::move(executable)), size_(size), out_(out), err_(err) {}
  ~RunSlots();  // interrupts and reaps what still runs
  RunSlots(const RunSlots&) = delete;
  RunSlots& operator=(const RunSlots&) = delete;

  bool has_room() const { return static_cast<int>(running_.size()) < size_; }
  bool idle() const { return running_.empty(); }
  // Starts run `index` (at `p.dir`, under its folder lock); false when it ended at once (done
  // already, or it could not start: p.exit_code says which).
  bool start(std::size_t index, PlannedRun& p);
  // The indices of the runs that have ended since the last call, their exit codes set.
  std::vector<std::size_t> reap(std::vector<PlannedRun>& runs);
  // SIGINT to every running run: they checkpoint and stop.
  void interrupt();

 private:
  struct Child {
    std::size_t index;
    pid_t pid;
  };
  std::filesystem::path executable_;
  int size_;
  std::ostream& out_;
  std::ostream& err_;
  std::vector<Child> running_;
};

}  // namespace rockfrac::app
