// `mpirun -np N rockfrac sweep SWEEP` (or `srun rockfrac sweep SWEEP` under Slurm): the runs of
// a sweep handed to the ranks of an MPI job. Built when CMake finds MPI (ROCKFRAC_MPI,
// ROCKFRAC_HAVE_MPI); docs/scaling.md.
//
// Rank 0 is the master: it prepares every run folder as a sweep on one machine does
// (app/study/sweep_runner.h), keeps the queue of unfinished runs, longest first
// (app/study/sweep_slots.h run_cost), and runs --jobs of them itself. Every other rank asks
// for a run whenever one of its --jobs slots is free and gets the next of the queue (dynamic
// assignment: a rank that drew short runs asks again sooner). Each run is the same child
// `rockfrac run DIR/scenario.toml` as on one machine, in its own folder, so the results are
// those of the serial sweep bit for bit; ranks on several machines need DIR on a shared file
// system. Messages are polled every 50 ms (MPI_Iprobe), never waited on, so a rank whose run
// computes takes no core.
//
// A kill of one rank ends the job (the MPI launcher's rule); the runs of every rank get
// SIGTERM (forwarded, or from the kernel when their rank is gone: app/sys/process.h), write a
// checkpoint and stop, and the same command again resumes them and skips the complete ones.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <vector>

#include "app/study/sweep_slots.h"

namespace rockfrac::app {

class InterruptSignals;

// MPI_Init on construction, MPI_Finalize on destruction; rank, ranks and the ranks on this node.
class MpiJob {
 public:
  MpiJob();
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  int ranks_on_node() const { return local_size_; }

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

// Rank 0: hands `order` (indices into runs) to its own slots and to the other ranks, each of
// which has `jobs` slots, and prints a line per run ended. False when interrupted.
bool run_master(const MpiJob& job, std::vector<PlannedRun>& runs,
                const std::vector<std::size_t>& order, RunSlots& slots, int jobs,
                InterruptSignals& signals, std::ostream& out);

// Every other rank: runs what the master hands it until told to stop.
void run_worker(const MpiJob& job, std::vector<PlannedRun>& runs, RunSlots& slots, int jobs,
                InterruptSignals& signals);

}  // namespace rockfrac::app
