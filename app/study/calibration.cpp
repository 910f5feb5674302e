#include "app/study/calibration.h"

#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "app/run/run_summary.h"
#include "app/study/calibration_output.h"
#include "app/sys/atomic_file.h"
#include "app/sys/process.h"
#include "engine/format.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

// The two tests of one iteration, as a sweep of two runs in DIR/iteration_KK/.
SweepRequest iteration_sweep(const CalibrateRequest& request, const ScenarioConfig& base,
                             const std::vector<double>& levers, int k) {
  const CalibrationPlan& plan = request.plan;
  char folder[32];
  std::snprintf(folder, sizeof folder, "iteration_%02d", k);
  SweepRequest sweep;
  sweep.plan.name = plan.name + "_" + folder;
  sweep.plan.file = plan.file;
  sweep.plan.base = plan.ucs_scenario;
  sweep.out_dir = request.out_dir / folder;
  sweep.jobs = request.jobs;
  std::vector<Override> overrides = plan.set;
  for (const Override& o : lever_overrides(plan, base, levers)) overrides.push_back(o);
  std::vector<std::pair<std::string, std::string>> varied;
  for (std::size_t l = 0; l < levers.size(); ++l)
    varied.emplace_back(lever_name(plan.levers[l].kind), format_number(levers[l]));
  for (const auto& [name, file] : {std::pair{"ucs", plan.ucs_scenario},
                                   std::pair{"brazilian", plan.brazilian_scenario}}) {
    SweepRun run{name, load_scenario(file, overrides), varied};
    run.scenario.config.scenario.name = plan.name + "_" + folder + "_" + name;
    sweep.plan.runs.push_back(std::move(run));
  }
  return sweep;
}

// UCS and E of the block, BTS of the disc, from the iteration's summary.json files.
FitIteration measure(const fs::path& dir, const std::vector<double>& levers) {
  FitIteration it;
  it.levers = levers;
  const RunResult ucs = read_run_summary(dir / "ucs" / "summary.json");
  const RunResult disc = read_run_summary(dir / "brazilian" / "summary.json");
  it.measured[static_cast<std::size_t>(TargetKind::ucs)] = ucs.strength;
  it.measured[static_cast<std::size_t>(TargetKind::brazilian)] = disc.strength;
  it.measured[static_cast<std::size_t>(TargetKind::youngs_modulus)] = ucs.loading_modulus;
  return it;
}

std::vector<double> start_values(const CalibrationPlan& plan) {
  std::vector<double> values;
  for (const CalibrationLever& l : plan.levers) values.push_back(l.start);
  return values;
}

// iterations.csv, report.md and granite.toml of what is done.
void write_outputs(const CalibrateRequest& request, const ScenarioConfig& base,
                   const std::vector<FitIteration>& history, const std::string& outcome) {
  const CalibrationPlan& plan = request.plan;
  write_file_atomically(request.out_dir / "iterations.csv", iterations_csv(plan, history));
  write_file_atomically(request.out_dir / "report.md",
                        calibration_markdown(plan, history, outcome));
  if (history.empty()) return;
  const std::size_t best = best_iteration(plan, history);
  write_file_atomically(
      request.out_dir / "granite.toml",
      granite_include(plan, base, history[best].levers,
                      {version_text() + ": rockfrac calibrate " + plan.file.string(),
                       "iteration " + std::to_string(best + 1) + " of " + request.out_dir.string() +
                           " (report.md); include it after the test's own scenario"}));
}

struct Outcome {
  int exit_code = exit_ok;
  std::string text;
};

// One iteration: run it (or find it done), measure, write; what comes next.
Outcome iterate(const CalibrateRequest& request, const SweepEnvironment& env,
                const ScenarioConfig& base, std::vector<FitIteration>& history,
                std::vector<double>& levers) {
  const int k = static_cast<int>(history.size()) + 1;
  const SweepRequest sweep = iteration_sweep(request, base, levers, k);
  *env.out << "rockfrac calibrate: iteration " << k << " in " << sweep.out_dir.string() << "\n"
           << std::flush;
  const int code = run_sweep(sweep, env);
  if (code == exit_interrupted)
    return {exit_interrupted, "Interrupted in iteration " + std::to_string(k) +
                                  ": its runs checkpointed; run the command again to resume."};
  if (code != exit_ok)
    return {exit_run_failed, "A run of iteration " + std::to_string(k) + " failed (see " +
                                 sweep.out_dir.string() + "/*/log.txt)."};
  history.push_back(measure(sweep.out_dir, levers));
  const FitStep step = next_step(request.plan, history);
  if (step.converged)
    return {exit_ok, "Converged at iteration " + std::to_string(k) + ": every target is met."};
  if (!step.saturated.empty()) {
    std::string text = "Stopped at iteration " + std::to_string(k) + ": saturated.";
    for (const std::string& s : step.saturated) text += "\n\n- " + s;
    return {exit_run_failed, text};
  }
  levers = step.next;
  if (k >= request.plan.max_iterations)
    return {exit_run_failed, "Stopped at max_iterations = " + std::to_string(k) +
                                 " without meeting every target."};
  return {-1, ""};  // go on
}

}  // namespace

int run_calibration(const CalibrateRequest& request, const SweepEnvironment& env) {
  InterruptSignals signals;  // a Ctrl-C between two iterations is seen here
  try {
    prepare_output_folder(request.out_dir);
    const ScenarioConfig base = load_scenario(request.plan.ucs_scenario, request.plan.set).config;
    std::vector<FitIteration> history;
    std::vector<double> levers = start_values(request.plan);
    Outcome outcome{-1, ""};
    while (outcome.exit_code < 0) {
      if (signals.take() > 0) {
        outcome = {exit_interrupted, "Interrupted after iteration " +
                                         std::to_string(history.size()) + "; run it again to go on."};
        break;
      }
      outcome = iterate(request, env, base, history, levers);
      write_outputs(request, base, history, outcome.text.empty() ? "Running." : outcome.text);
    }
    *env.out << "\n" << calibration_markdown(request.plan, history, outcome.text) << "\nwrote "
             << (request.out_dir / "report.md").string() << ", iterations.csv and granite.toml\n";
    return outcome.exit_code;
  } catch (const std::exception& e) {
    *env.err << "rockfrac calibrate: " << e.what() << "\n";
    return exit_run_failed;
  }
}

}  // namespace rockfrac::app
