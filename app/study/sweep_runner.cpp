#include "app/study/sweep_runner.h"

#include <deque>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "app/config/scenario.h"
#include "app/study/sweep_slots.h"
#include "app/sys/atomic_file.h"
#include "app/sys/process.h"
#ifdef ROCKFRAC_HAVE_MPI
#include "app/study/sweep_mpi.h"
#endif

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

// Every run's folder and configuration; `write` (one machine, or the MPI master) writes each
// scenario.toml and skips the runs already complete.
std::vector<PlannedRun> plan_runs(const SweepRequest& request, int threads, bool write,
                                  std::ostream& out) {
  if (write) prepare_output_folder(request.out_dir);
  std::vector<PlannedRun> planned;
  for (const SweepRun& run : request.plan.runs) {
    PlannedRun p;
    p.run = &run;
    p.dir = request.out_dir / run.name;
    p.config = run.scenario.config;
    if (threads > 0) p.config.run.threads = threads;
    p.cost = run_cost(p.config);
    if (write) {
      prepare_output_folder(p.dir);
      write_file_atomically(p.dir / "scenario.toml",
                            dump_config(p.config, {version_text() + ": run " + run.name +
                                                   " of sweep " + request.plan.file.string()}));
      if (already_done(p.dir, p.config)) {
        p.exit_code = 0;
        out << "skipped " << run.name << ": complete in " << p.dir.string() << "\n";
      }
    }
    planned.push_back(std::move(p));
  }
  return planned;
}

// The runs on this machine, longest first, at most `jobs` at a time; false when interrupted.
bool run_locally(std::vector<PlannedRun>& runs, RunSlots& slots, InterruptSignals& signals,
                 std::ostream& out) {
  const std::vector<std::size_t> order = longest_first(runs);
  std::deque<std::size_t> queue(order.begin(), order.end());
  std::size_t done = 0;
  bool interrupted = false;
  auto ended = [&](std::size_t k) {
    out << "[" << ++done << "/" << order.size() << "] " << runs[k].run->name << ": "
        << outcome_text(runs[k].exit_code) << " (" << (runs[k].dir / "log.txt").string() << ")\n"
        << std::flush;
  };
  while (!queue.empty() || !slots.idle()) {
    while (!interrupted && !queue.empty() && slots.has_room()) {
      const std::size_t k = queue.front();
      queue.pop_front();
      if (!slots.start(k, runs[k])) ended(k);
    }
    if (signals.wait(0.1) && !interrupted) {
      out << "rockfrac sweep: interrupt: the running runs checkpoint and stop; no new runs "
             "start\n" << std::flush;
      interrupted = true;
      slots.interrupt();
    }
    for (std::size_t k : slots.reap(runs)) ended(k);
    if (interrupted && slots.idle()) break;
  }
  return !interrupted;
}

// strengths.csv and strengths.md of what is done; the exit code of the sweep.
int write_strengths(const SweepRequest& request, const std::vector<PlannedRun>& planned,
                    bool finished, std::ostream& out) {
  std::vector<StrengthRow> rows;
  for (const PlannedRun& p : planned) {
    StrengthRow row{p.run->name, p.run->varied, false, {}};
    try {
      row.result = read_run_summary(p.dir / "summary.json");
      row.has_result = true;
    } catch (const std::exception&) {
    }
    rows.push_back(std::move(row));
  }
  write_file_atomically(request.out_dir / "strengths.csv", strengths_csv(rows));
  write_file_atomically(request.out_dir / "strengths.md",
                        "# Sweep " + request.plan.name + "\n\n" + strengths_markdown(rows));
  out << "\n" << strengths_markdown(rows) << "\nwrote "
      << (request.out_dir / "strengths.csv").string() << " and strengths.md\n";
  if (!finished) return exit_interrupted;
  for (const PlannedRun& p : planned)
    if (p.exit_code != 0) return exit_run_failed;
  return exit_ok;
}

int run_on_one_machine(const SweepRequest& request, const SweepEnvironment& env,
                       InterruptSignals& signals) {
  std::vector<PlannedRun> planned = plan_runs(request, threads_per_run(request.jobs, 1), true, *env.out);
  bool finished = false;
  {
    RunSlots slots(env.executable, request.jobs, *env.out, *env.err);
    finished = run_locally(planned, slots, signals, *env.out);
  }
  return write_strengths(request, planned, finished, *env.out);
}

#ifdef ROCKFRAC_HAVE_MPI
int run_on_ranks(const SweepRequest& request, const SweepEnvironment& env,
                 InterruptSignals& signals) {
  MpiJob job;  // after InterruptSignals: MPI's threads inherit the blocked mask
  if (job.size() == 1) return run_on_one_machine(request, env, signals);
  const int threads = threads_per_run(request.jobs, job.ranks_on_node());
  if (job.rank() != 0) {
    std::vector<PlannedRun> planned = plan_runs(request, threads, false, *env.out);
    RunSlots slots(env.executable, request.jobs, *env.out, *env.err);
    run_worker(job, planned, slots, request.jobs, signals);
    return exit_ok;
  }
  std::vector<PlannedRun> planned = plan_runs(request, threads, true, *env.out);
  *env.out << "rockfrac sweep: " << job.size() << " MPI ranks x " << request.jobs << " runs at a time, "
           << (threads > 0 ? std::to_string(threads) : std::string("the scenario's"))
           << " threads per run\n" << std::flush;
  bool finished = false;
  {
    RunSlots slots(env.executable, request.jobs, *env.out, *env.err);
    finished = run_master(job, planned, longest_first(planned), slots, request.jobs, signals, *env.out);
  }
  return write_strengths(request, planned, finished, *env.out);
}
#endif

}  // namespace

int run_sweep(const SweepRequest& request, const SweepEnvironment& env) {
  InterruptSignals signals;  // before any thread (MPI's too); children get an empty mask
  try {
#ifdef ROCKFRAC_HAVE_MPI
    if (launched_as_rank()) return run_on_ranks(request, env, signals);
#else
    if (launched_as_rank())
      throw std::runtime_error(
          "started by an MPI launcher, but this rockfrac was built without MPI (install "
          "libopenmpi-dev, e.g. scripts/install-deps.sh --with-mpi, and build again); every rank "
          "would run the whole sweep into the same folder");
#endif
    return run_on_one_machine(request, env, signals);
  } catch (const std::exception& e) {
    *env.err << "rockfrac sweep: " << e.what() << "\n";
    return exit_run_failed;
  }
}

}  // namespace rockfrac::app
