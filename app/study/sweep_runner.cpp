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

std::string cell(double v) { return std::isfinite(v) ? format_number(v) : ""; }
std::string cell_in(double v, double unit) {
  return std::isfinite(v) ? format_significant(v / unit, 4) : "-";
}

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

namespace {

// The result cells of a row, formatted by `number` (a value and its display unit).
template <class Format>
std::vector<std::string> result_cells(const RunResult& r, Format number) {
  return {number(r.strain_rate, 1.0),
          number(r.peak_force, 1e3),
          number(r.strength, 1e6),
          number(r.time_of_peak, 1e-6),
          number(r.first_crack_time, 1e-6),
          number(r.first_crack_fraction, 1.0),
          number(r.mean_pressure_at_peak, 1e6),
          std::to_string(r.fragments)};
}

std::string joined(const std::vector<std::string>& cells, const std::string& separator) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line.append(separator);
    line.append(cells[i]);
  }
  return line;
}

}  // namespace

std::string strengths_csv(const std::vector<StrengthRow>& rows) {
  std::vector<std::string> header = {"run"};
  if (!rows.empty())
    for (const auto& [key, value] : rows.front().varied) header.push_back(key);
  for (const char* name : {"strain_rate_per_s", "peak_force_N_per_m", "strength_Pa",
                           "time_of_peak_s", "first_crack_time_s", "first_crack_fraction_of_peak",
                           "mean_pressure_at_peak_Pa", "fragments", "status", "stop_reason"})
    header.emplace_back(name);
  std::string text = joined(header, ",") + "\n";
  for (const StrengthRow& row : rows) {
    std::vector<std::string> cells = {row.run};
    for (const auto& [key, value] : row.varied) cells.push_back("\"" + value + "\"");
    if (row.has_result) {
      // SI values as in summary.json, whatever the display unit
      for (std::string& c : result_cells(row.result, [](double v, double) { return cell(v); }))
        cells.push_back(std::move(c));
      cells.push_back(row.result.status);
      cells.push_back(row.result.stop_reason);
    } else {
      cells.resize(cells.size() + 8);
      cells.push_back("missing");
      cells.emplace_back();
    }
    text += joined(cells, ",") + "\n";
  }
  return text;
}

std::string strengths_markdown(const std::vector<StrengthRow>& rows) {
  std::vector<std::string> header = {"run"};
  if (!rows.empty())
    for (const auto& [key, value] : rows.front().varied) header.push_back(key);
  for (const char* name : {"strain rate [1/s]", "peak force [kN/m]", "strength [MPa]",
                           "time of peak [us]", "first crack [us]", "crack / peak force",
                           "mean pressure at peak [MPa]", "fragments", "status"})
    header.emplace_back(name);
  std::string text = "| " + joined(header, " | ") + " |\n|";
  for (std::size_t i = 0; i < header.size(); ++i) text.append("---|");
  text.append("\n");
  for (const StrengthRow& row : rows) {
    std::vector<std::string> cells = {row.run};
    for (const auto& [key, value] : row.varied) cells.push_back(value);
    if (row.has_result) {
      for (std::string& c : result_cells(row.result, cell_in)) cells.push_back(std::move(c));
      cells.push_back(row.result.status + " (" + row.result.stop_reason + ")");
    } else {
      cells.resize(cells.size() + 8, "-");
      cells.push_back("missing");
    }
    text += "| " + joined(cells, " | ") + " |\n";
  }
  return text;
}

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
