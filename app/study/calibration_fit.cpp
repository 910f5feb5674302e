#include "app/study/calibration_fit.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "app/config/units.h"
#include "engine/format.h"

namespace rockfrac::app {

namespace {

using Matrix = std::vector<std::vector<double>>;

std::size_t index_of(TargetKind kind) { return static_cast<std::size_t>(kind); }

// J of the first iteration: each lever's exponent on the target it is meant for.
Matrix initial_jacobian(const CalibrationPlan& plan) {
  Matrix j(target_count, std::vector<double>(plan.levers.size(), 0.0));
  for (std::size_t l = 0; l < plan.levers.size(); ++l)
    j[index_of(plan.levers[l].target)][l] = plan.levers[l].exponent;
  return j;
}

// Broyden's rank-one update over every pair of consecutive iterations, row by row (a target
// not measured in either iteration keeps its row).
Matrix learnt_jacobian(const CalibrationPlan& plan, const std::vector<FitIteration>& history) {
  Matrix j = initial_jacobian(plan);
  for (std::size_t k = 1; k < history.size(); ++k) {
    std::vector<double> dp(plan.levers.size());
    double norm = 0.0;
    for (std::size_t l = 0; l < dp.size(); ++l) {
      dp[l] = std::log(history[k].levers[l] / history[k - 1].levers[l]);
      norm += dp[l] * dp[l];
    }
    if (norm < 1e-12) continue;  // the same levers twice: nothing to learn
    for (std::size_t t = 0; t < target_count; ++t) {
      const double dy = std::log(history[k].measured[t] / history[k - 1].measured[t]);
      if (!std::isfinite(dy)) continue;
      double predicted = 0.0;
      for (std::size_t l = 0; l < dp.size(); ++l) predicted += j[t][l] * dp[l];
      for (std::size_t l = 0; l < dp.size(); ++l) j[t][l] += (dy - predicted) * dp[l] / norm;
    }
  }
  return j;
}

// Solves a x = b (n x n) by Gaussian elimination with partial pivoting; nullopt if singular.
std::optional<std::vector<double>> solve(Matrix a, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    if (std::abs(a[pivot][c]) < 1e-9) return std::nullopt;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for (std::size_t r = c + 1; r < n; ++r) {
      const double f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < n; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  std::vector<double> x(n);
  for (std::size_t c = n; c-- > 0;) {
    double s = b[c];
    for (std::size_t k = c + 1; k < n; ++k) s -= a[c][k] * x[k];
    x[c] = s / a[c][c];
  }
  return x;
}

bool at_bound_outward(const CalibrationLever& lever, double value, double direction) {
  const double tiny = 1e-12;
  return (direction > 0 && value >= lever.max * (1 - tiny)) ||
         (direction < 0 && value <= lever.min * (1 + tiny));
}

// Why no lever of target t moves it further: each lever's value, bounds and response.
std::string saturation_text(const CalibrationPlan& plan, const CalibrationTarget& target,
                            double measured, const std::vector<double>& values, const Matrix& j) {
  const char* unit = target.kind == TargetKind::youngs_modulus ? "GPa" : "MPa";
  std::string text = target_name(target.kind) + " = " + format_quantity(measured, unit) +
                     " against " + format_quantity(target.value, unit) + " +- " +
                     format_quantity(target.tolerance, unit) + ", and no lever moves it further:";
  for (std::size_t l = 0; l < plan.levers.size(); ++l) {
    const CalibrationLever& lever = plan.levers[l];
    if (lever.target != target.kind) continue;
    const double response = j[index_of(target.kind)][l];
    text += " " + lever_name(lever.kind) + " = " + format_number(values[l]) + " (bounds " +
            format_number(lever.min) + ".." + format_number(lever.max) + ", d ln " +
            target_name(target.kind) + " / d ln lever = " + format_number(response) +
            (std::abs(response) < min_response ? ": no response" : ": at its bound") + ");";
  }
  text.pop_back();
  return text;
}

}  // namespace

bool within_tolerance(const CalibrationTarget& target, double measured) {
  return std::abs(measured - target.value) <= target.tolerance;
}

double ucs_over_brazilian(const FitIteration& it) {
  return it.measured[index_of(TargetKind::ucs)] / it.measured[index_of(TargetKind::brazilian)];
}

FitStep next_step(const CalibrationPlan& plan, const std::vector<FitIteration>& history) {
  for (const FitIteration& it : history)
    if (it.levers.size() != plan.levers.size())
      throw std::logic_error("calibration: an iteration with " + std::to_string(it.levers.size()) +
                             " lever values for " + std::to_string(plan.levers.size()) + " levers");
  const FitIteration& last = history.back();
  FitStep step;
  step.jacobian = learnt_jacobian(plan, history);
  step.next = last.levers;
  const Matrix& j = step.jacobian;
  std::vector<std::size_t> rows, columns;  // active targets (TargetKind index) and their levers
  std::vector<double> residual;
  bool all_within = true;
  for (const CalibrationTarget& target : plan.targets) {
    const std::size_t t = index_of(target.kind);
    const double y = last.measured[t];
    if (!(y > 0.0))
      throw std::runtime_error("no measured " + target_name(target.kind) + " in the last iteration");
    const bool within = within_tolerance(target, y);
    all_within = all_within && within;
    const double r = within ? 0.0 : std::log(target.value / y);
    std::optional<std::size_t> active;
    for (std::size_t l = 0; l < plan.levers.size() && !active; ++l) {
      if (plan.levers[l].target != target.kind || std::abs(j[t][l]) < min_response) continue;
      if (!within && at_bound_outward(plan.levers[l], last.levers[l], r / j[t][l])) continue;
      active = l;
    }
    if (!active) {
      if (!within) step.saturated.push_back(saturation_text(plan, target, y, last.levers, j));
      continue;
    }
    rows.push_back(t);
    columns.push_back(*active);
    residual.push_back(r);
  }
  const double ratio = ucs_over_brazilian(last);
  const bool ratio_ok = !(plan.min_ucs_over_brazilian > 0) || ratio >= plan.min_ucs_over_brazilian;
  if (all_within) {
    step.converged = ratio_ok;
    if (!ratio_ok)
      step.saturated.push_back("every target is within its tolerance but UCS / BTS = " +
                               format_number(ratio) + " < " +
                               format_number(plan.min_ucs_over_brazilian) +
                               ", and the ratio has no lever of its own");
    return step;
  }
  Matrix a(rows.size(), std::vector<double>(rows.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows.size(); ++c) a[r][c] = j[rows[r]][columns[c]];
  std::optional<std::vector<double>> dp = solve(a, residual);
  if (!dp) {  // singular: each target by its own lever alone
    dp = std::vector<double>(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) (*dp)[r] = residual[r] / a[r][r];
  }
  const double cap = std::log(plan.max_step);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const CalibrationLever& lever = plan.levers[columns[c]];
    const double d = std::clamp(plan.damping * (*dp)[c], -cap, cap);
    step.next[columns[c]] = std::clamp(last.levers[columns[c]] * std::exp(d), lever.min, lever.max);
  }
  return step;
}

}  // namespace rockfrac::app
