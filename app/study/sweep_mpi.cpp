#include "app/study/sweep_mpi.h"

#include <mpi.h>

#include <array>
#include <deque>
#include <ostream>
#include <string>

#include "app/cli/requests.h"
#include "app/sys/process.h"

namespace rockfrac::app {

namespace {

// Tags: a rank's report to the master {run index or -1 for "a slot is free", exit code};
// the master's answer {run index, or -1: no more runs for that slot}; the master's interrupt.
constexpr int tag_report = 1, tag_assign = 2, tag_interrupt = 3;
constexpr double poll_seconds = 0.05;

using Message = std::array<int, 2>;

void send(const Message& m, int to, int tag) {
  MPI_Send(m.data(), 2, MPI_INT, to, tag, MPI_COMM_WORLD);
}

// A waiting message of `tag` from `from` (MPI_ANY_SOURCE: any rank); false when none waits.
bool receive(int from, int tag, Message& m, int& source) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return false;
  MPI_Recv(m.data(), 2, MPI_INT, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  source = status.MPI_SOURCE;
  return true;
}

class Master {
 public:
  Master(const MpiJob& job, std::vector<PlannedRun>& runs, const std::vector<std::size_t>& order,
         RunSlots& slots, int jobs, std::ostream& out)
      : runs_(runs), queue_(order.begin(), order.end()), slots_(slots), out_(out),
        total_(order.size()), ranks_(job.size()), stops_due_((job.size() - 1) * jobs) {}

  bool run(InterruptSignals& signals) {
    while (true) {
      start_local();
      for (std::size_t k : slots_.reap(runs_)) ended(k, 0);
      answer_ranks();
      if (slots_.idle() && (queue_.empty() || interrupted_) && stops_due_ == 0) break;
      if (signals.wait(poll_seconds)) interrupt();
    }
    return !interrupted_;
  }

 private:
  void start_local() {
    while (!interrupted_ && slots_.has_room() && !queue_.empty()) {
      const std::size_t k = queue_.front();
      queue_.pop_front();
      if (!slots_.start(k, runs_[k])) ended(k, 0);
    }
  }

  // Each report frees one slot of its rank: it gets the next run or its stop.
  void answer_ranks() {
    Message m{};
    int source = 0;
    while (receive(MPI_ANY_SOURCE, tag_report, m, source)) {
      if (m[0] >= 0) {
        runs_[m[0]].exit_code = m[1];
        ended(static_cast<std::size_t>(m[0]), source);
      }
      if (!interrupted_ && !queue_.empty()) {
        send({static_cast<int>(queue_.front()), 0}, source, tag_assign);
        queue_.pop_front();
      } else {
        send({-1, 0}, source, tag_assign);
        --stops_due_;
      }
    }
  }

  void ended(std::size_t k, int rank) {
    const PlannedRun& p = runs_[k];
    out_ << "[" << ++done_ << "/" << total_ << "] " << p.run->name << ": "
         << outcome_text(p.exit_code) << " (rank " << rank << ", " << (p.dir / "log.txt").string()
         << ")\n" << std::flush;
  }

  void interrupt() {
    if (interrupted_) return;
    interrupted_ = true;
    out_ << "rockfrac sweep: interrupt: the running runs checkpoint and stop; no new runs start\n"
         << std::flush;
    slots_.interrupt();
    for (int r = 1; r < ranks_; ++r) send({0, 0}, r, tag_interrupt);
  }

  std::vector<PlannedRun>& runs_;
  std::deque<std::size_t> queue_;
  RunSlots& slots_;
  std::ostream& out_;
  std::size_t total_, done_ = 0;
  int ranks_;
  int stops_due_;  // slots of the other ranks not yet told to stop
  bool interrupted_ = false;
};

}  // namespace

MpiJob::MpiJob() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &local_size_);
  MPI_Comm_free(&node);
}

MpiJob::~MpiJob() { MPI_Finalize(); }

bool run_master(const MpiJob& job, std::vector<PlannedRun>& runs,
                const std::vector<std::size_t>& order, RunSlots& slots, int jobs,
                InterruptSignals& signals, std::ostream& out) {
  return Master(job, runs, order, slots, jobs, out).run(signals);
}

void run_worker(const MpiJob& job, std::vector<PlannedRun>& runs, RunSlots& slots, int jobs,
                InterruptSignals& signals) {
  (void)job;
  for (int k = 0; k < jobs; ++k) send({-1, 0}, 0, tag_report);
  int stops = 0;
  bool interrupted = false;
  Message m{};
  int source = 0;
  while (stops < jobs || !slots.idle()) {
    for (std::size_t k : slots.reap(runs)) send({static_cast<int>(k), runs[k].exit_code}, 0, tag_report);
    while (receive(0, tag_assign, m, source)) {
      if (m[0] < 0) {
        ++stops;
      } else if (interrupted) {  // not started: it stays for the next sweep
        send({m[0], exit_interrupted}, 0, tag_report);
      } else if (!slots.start(static_cast<std::size_t>(m[0]), runs[m[0]])) {
        send({m[0], runs[m[0]].exit_code}, 0, tag_report);
      }
    }
    if (receive(0, tag_interrupt, m, source) || signals.wait(poll_seconds)) {
      interrupted = true;
      slots.interrupt();
    }
  }
}

}  // namespace rockfrac::app
