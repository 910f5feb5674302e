#include "app/study/sweep_runner.h"

#include <signal.h>
#include <sys/wait.h>

#include <cmath>
#include <deque>
#include <ostream>

#include "app/config/scenario.h"
#include "app/sys/atomic_file.h"
#include "app/sys/process.h"
#include "engine/format.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

struct PlannedRun {
  const SweepRun* run = nullptr;
  fs::path dir;
  ScenarioConfig config;  // as written to scenario.toml
  bool resume = false;
  pid_t pid = -1;
  int exit_code = -1;
};

// Whether dir holds the complete result of this configuration (the thread count aside:
// results do not depend on it, and --jobs sets it).
bool already_done(const fs::path& dir, const ScenarioConfig& config) {
  std::error_code ec;
  if (!fs::exists(dir / "summary.json", ec)) return false;
  try {
    const RunResult r = read_run_summary(dir / "summary.json");
    if (r.status != "complete") return false;
    ScenarioConfig done = load_scenario_text(r.config_toml, (dir / "summary.json").string()).config;
    done.run.threads = config.run.threads;
    return done == config;
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<std::string> child_arguments(const fs::path& executable, const PlannedRun& p) {
  std::vector<std::string> argv = {executable.string(), "run", (p.dir / "scenario.toml").string()};
  if (p.resume) {
    argv.insert(argv.end(), {"--resume", p.dir.string()});
  } else {
    argv.insert(argv.end(), {"--out", p.dir.string()});
  }
  return argv;
}

class Scheduler {
 public:
  Scheduler(std::vector<PlannedRun>& runs, const SweepEnvironment& env, int jobs)
      : runs_(runs), env_(env), jobs_(jobs) {}

  // Runs everything; false when interrupted.
  bool run_all(InterruptSignals& signals) {
    std::deque<PlannedRun*> queue;
    for (PlannedRun& p : runs_)
      if (p.exit_code != 0) queue.push_back(&p);
    const std::size_t total = queue.size();
    std::size_t done = 0;
    while (!queue.empty() || !running_.empty()) {
      while (!interrupted_ && !queue.empty() && static_cast<int>(running_.size()) < jobs_) {
        start(*queue.front());
        queue.pop_front();
      }
      if (signals.wait(0.1)) interrupt();
      for (auto it = running_.begin(); it != running_.end();) {
        int status = 0;
        if (waitpid((*it)->pid, &status, WNOHANG) != (*it)->pid) {
          ++it;
          continue;
        }
        PlannedRun& p = **it;
        p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        *env_.out << "[" << ++done << "/" << total << "] " << p.run->name << ": "
                  << (p.exit_code == 0     ? "done"
                      : p.exit_code == 130 ? "interrupted (checkpointed)"
                                           : "failed with exit code " + std::to_string(p.exit_code))
                  << " (" << (p.dir / "log.txt").string() << ")\n"
                  << std::flush;
        it = running_.erase(it);
      }
      if (interrupted_ && running_.empty()) break;
    }
    return !interrupted_;
  }

 private:
  void start(PlannedRun& p) {
    std::string error;
    p.pid = start_process(child_arguments(env_.executable, p), p.dir / "log.txt", true, error);
    if (p.pid < 0) {
      p.exit_code = -1;
      *env_.err << "rockfrac sweep: " << p.run->name << ": " << error << "\n";
      return;
    }
    *env_.out << "started " << p.run->name << (p.resume ? " (resuming its checkpoint)" : "") << "\n"
              << std::flush;
    running_.push_back(&p);
  }

  void interrupt() {
    if (!interrupted_)
      *env_.err << "rockfrac sweep: interrupt: stopping the " << running_.size()
                << " running runs (they checkpoint); no new runs start\n";
    interrupted_ = true;
    for (PlannedRun* p : running_) kill(p->pid, SIGINT);
  }

  std::vector<PlannedRun>& runs_;
  const SweepEnvironment& env_;
  int jobs_;
  std::vector<PlannedRun*> running_;
  bool interrupted_ = false;
};

}  // namespace

int run_sweep(const SweepRequest& request, const SweepEnvironment& env) {
  InterruptSignals signals;  // the sweep has no threads; children get an empty mask
  try {
    prepare_output_folder(request.out_dir);
    std::vector<PlannedRun> planned;
    for (const SweepRun& run : request.plan.runs) {
      PlannedRun p;
      p.run = &run;
      p.dir = request.out_dir / run.name;
      p.config = run.scenario.config;
      if (request.jobs > 1) p.config.run.threads = 1;
      prepare_output_folder(p.dir);
      write_file_atomically(p.dir / "scenario.toml",
                            dump_config(p.config, {version_text() + ": run " + run.name +
                                                   " of sweep " + request.plan.file.string()}));
      std::error_code ec;
      if (already_done(p.dir, p.config)) {
        p.exit_code = 0;
        *env.out << "skipped " << run.name << ": complete in " << p.dir.string() << "\n";
      } else {
        p.resume = fs::exists(p.dir / "checkpoint.bin", ec);
      }
      planned.push_back(std::move(p));
    }
    Scheduler scheduler(planned, env, request.jobs);
    const bool finished = scheduler.run_all(signals);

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
    *env.out << "\n"
             << strengths_markdown(rows) << "\nwrote "
             << (request.out_dir / "strengths.csv").string() << " and strengths.md\n";
    if (!finished) return exit_interrupted;
    for (const PlannedRun& p : planned)
      if (p.exit_code != 0) return exit_run_failed;
    return exit_ok;
  } catch (const std::exception& e) {
    *env.err << "rockfrac sweep: " << e.what() << "\n";
    return exit_run_failed;
  }
}

}  // namespace rockfrac::app
