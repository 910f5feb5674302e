#include "app/study/sweep_slots.h"

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <ostream>

#include "app/config/memory_estimate.h"
#include "app/run/run_summary.h"
#include "app/sys/process.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

// c_max of the steps estimate [m/s]: about granite P wave speed; only ratios of costs matter.
constexpr double reference_sound_speed = 5000.0;

double run_cost(const ScenarioConfig& config) {
  const SimulationConfig& s = config.simulation;
  const double particles = static_cast<double>(estimate_memory(config).sample_particles);
  const double h = s.solver.smoothing_length_ratio * s.lattice.spacing;  // [m]
  double end_time = INFINITY;                                              // [s]
  if (s.loading.stop_nominal_strain > 0 && s.loading.strain_rate > 0)
    end_time = s.loading.stop_nominal_strain / s.loading.strain_rate;
  if (config.stop.end_time > 0) end_time = std::min(end_time, config.stop.end_time);
  if (!std::isfinite(end_time)) end_time = 1e-3;  // no time cap: all alike
  double steps = end_time * reference_sound_speed / (s.solver.courant * h);
  if (config.stop.max_steps > 0) steps = std::min(steps, static_cast<double>(config.stop.max_steps));
  return particles * steps;
}

std::vector<std::size_t> longest_first(const std::vector<PlannedRun>& runs) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (runs[k].exit_code != 0) order.push_back(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return runs[a].cost > runs[b].cost; });
  return order;
}

int threads_per_run(int slots, int ranks_here) {
  cpu_set_t set;
  CPU_ZERO(&set);
  const long online = std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
  int cores = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : static_cast<int>(online);
  if (cores >= online) cores /= std::max(1, ranks_here);  // not bound: the ranks share them
  if (slots <= 1 && ranks_here <= 1) return 0;
  return std::max(1, cores / std::max(1, slots));
}

bool launched_as_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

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

std::string outcome_text(int exit_code) {
  if (exit_code == 0) return "done";
  if (exit_code == 130) return "interrupted (checkpointed)";
  return "failed with exit code " + std::to_string(exit_code);
}

RunSlots::~RunSlots() {
  interrupt();
  for (const Child& c : running_) wait_process(c.pid);
}

bool RunSlots::start(std::size_t index, PlannedRun& p) {
  try {
    bool waited = false;
    FolderLock lock(p.dir, &waited);
    if (waited)
      out_ << "waited for an earlier run in " << p.dir.string() << " to stop\n" << std::flush;
    if (already_done(p.dir, p.config)) {
      p.exit_code = 0;
      out_ << "skipped " << p.run->name << ": complete in " << p.dir.string() << "\n" << std::flush;
      return false;
    }
    std::error_code ec;
    const bool resume = fs::exists(p.dir / "checkpoint.bin", ec);
    std::vector<std::string> argv = {executable_.string(), "run", (p.dir / "scenario.toml").string()};
    if (resume) argv.insert(argv.end(), {"--resume", p.dir.string()});
    else argv.insert(argv.end(), {"--out", p.dir.string()});
    std::string error;
    const pid_t pid = start_supervised_process(argv, p.dir / "log.txt", error);
    lock.hand_over();  // the child holds the lock from here on
    if (pid < 0) {
      p.exit_code = 127;
      err_ << "rockfrac sweep: " << p.run->name << ": " << error << "\n";
      return false;
    }
    out_ << "started " << p.run->name << (resume ? " (resuming its checkpoint)" : "") << "\n"
         << std::flush;
    running_.push_back({index, pid});
    return true;
  } catch (const std::exception& e) {
    p.exit_code = 127;
    err_ << "rockfrac sweep: " << p.run->name << ": " << e.what() << "\n";
    return false;
  }
}

std::vector<std::size_t> RunSlots::reap(std::vector<PlannedRun>& runs) {
  std::vector<std::size_t> ended;
  for (auto it = running_.begin(); it != running_.end();) {
    int status = 0;
    if (waitpid(it->pid, &status, WNOHANG) != it->pid) {
      ++it;
      continue;
    }
    runs[it->index].exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    ended.push_back(it->index);
    it = running_.erase(it);
  }
  return ended;
}

void RunSlots::interrupt() {
  for (const Child& c : running_) kill(c.pid, SIGINT);
}

}  // namespace rockfrac::app
