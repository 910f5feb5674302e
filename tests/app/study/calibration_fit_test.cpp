// The update rule of `rockfrac calibrate` (app/study/calibration_fit.h, docs/materials.md
// §7.9) on synthetic power-law models y_t = c_t prod_l p_l^a_tl: it converges, keeps the
// levers within their bounds, moves on to a target's second lever when the first has no
// response or is at its bound, and reports a saturated target with numbers.
#include "app/study/calibration_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace rockfrac::app {
namespace {

using Model = std::function<FitIteration(const std::vector<double>&)>;

CalibrationTarget target(TargetKind kind, double value, double tolerance) {
  return {kind, value, tolerance, "synthetic"};
}

CalibrationLever lever(LeverKind kind, TargetKind target, double start, double min, double max,
                       double exponent) {
  return {kind, target, start, min, max, exponent};
}

// The three targets of Lac du Bonnet and a model with the couplings of the SPH runs: UCS
// grows with sigma_c^0.8 and with (factor sigma_t)^0.3 (the shear channel's tension side),
// BTS with sigma_t and G_f^0.13, E with the E scale; the first guesses are off by 25-50 %.
CalibrationPlan granite_plan() {
  CalibrationPlan plan;
  plan.targets = {target(TargetKind::ucs, 200e6, 30e6), target(TargetKind::brazilian, 8.8e6, 1.5e6),
                  target(TargetKind::youngs_modulus, 66.5e9, 6.65e9)};
  plan.min_ucs_over_brazilian = 15;
  plan.levers = {lever(LeverKind::youngs_modulus_scale, TargetKind::youngs_modulus, 1, 0.5, 1.5, 1),
                 lever(LeverKind::compressive_strength_scale, TargetKind::ucs, 1, 0.5, 5, 0.6),
                 lever(LeverKind::tensile_strength_scale, TargetKind::brazilian, 1, 0.3, 3, 0.75)};
  plan.max_iterations = 10;
  plan.damping = 0.8;
  plan.max_step = 2.0;
  return plan;
}

FitIteration granite_model(const std::vector<double>& p) {
  FitIteration it;
  it.levers = p;
  it.measured = {71.1e6 * std::pow(p[1], 0.8) * std::pow(p[2], 0.3), 10.6e6 * p[2],
                 76.8e9 * p[0]};
  return it;
}

// Runs the rule from the levers' start until it converges or stops; the history.
std::vector<FitIteration> fit(const CalibrationPlan& plan, const Model& model, FitStep& last) {
  std::vector<double> p;
  for (const CalibrationLever& l : plan.levers) p.push_back(l.start);
  std::vector<FitIteration> history;
  for (int k = 0; k < plan.max_iterations; ++k) {
    history.push_back(model(p));
    last = next_step(plan, history);
    if (last.converged || !last.saturated.empty()) break;
    for (std::size_t l = 0; l < p.size(); ++l) {
      EXPECT_GE(last.next[l], plan.levers[l].min);
      EXPECT_LE(last.next[l], plan.levers[l].max);
      // no step larger than max_step
      EXPECT_LE(std::abs(std::log(last.next[l] / p[l])), std::log(plan.max_step) + 1e-12);
    }
    p = last.next;
  }
  return history;
}

TEST(CalibrationFit, ConvergesOnACoupledPowerLawWithinAFewIterations) {
  FitStep last;
  const CalibrationPlan plan = granite_plan();
  const std::vector<FitIteration> history = fit(plan, granite_model, last);
  ASSERT_TRUE(last.converged);
  EXPECT_TRUE(last.saturated.empty());
  EXPECT_LE(history.size(), 6u);
  const FitIteration& end = history.back();
  for (const CalibrationTarget& t : plan.targets)
    EXPECT_TRUE(within_tolerance(t, end.measured[static_cast<std::size_t>(t.kind)]))
        << target_name(t.kind) << " " << end.measured[static_cast<std::size_t>(t.kind)];
  EXPECT_GE(ucs_over_brazilian(end), 15.0);
}

TEST(CalibrationFit, AnExactLinearLeverConvergesInOneStepWithoutDamping) {
  CalibrationPlan plan;
  plan.targets = {target(TargetKind::youngs_modulus, 66.5e9, 0.1e9)};
  plan.levers = {lever(LeverKind::youngs_modulus_scale, TargetKind::youngs_modulus, 1, 0.5, 1.5, 1)};
  plan.damping = 1.0;
  FitStep last;
  auto model = [](const std::vector<double>& p) {
    FitIteration it = granite_model({p[0], 1, 1});
    it.levers = p;
    return it;
  };
  const auto history = fit(plan, model, last);
  ASSERT_EQ(history.size(), 2u);
  EXPECT_TRUE(last.converged);
  EXPECT_NEAR(history[1].levers[0], 66.5 / 76.8, 1e-12);
}

TEST(CalibrationFit, ATargetWithinToleranceHoldsItsLever) {
  CalibrationPlan plan = granite_plan();
  plan.targets[1].tolerance = 3e6;  // BTS 10.6 is within 8.8 +- 3
  std::vector<FitIteration> history = {granite_model({1, 1, 1})};
  const FitStep step = next_step(plan, history);
  EXPECT_EQ(step.next[2], 1.0);
  EXPECT_GT(step.next[1], 1.0);  // UCS is too low: sigma_c goes up
  EXPECT_LT(step.next[0], 1.0);  // E is too high
}

// sigma_c is capped at 1.5: UCS can reach 71.1 x 1.5^0.8 = 98 MPa at most, and the factor
// (the second UCS lever) does not respond. The fit says so and stops.
TEST(CalibrationFit, ReportsASaturatedTargetWithItsLeversAndNumbers) {
  CalibrationPlan plan = granite_plan();
  plan.levers[1].max = 1.5;
  plan.levers.push_back(lever(LeverKind::shear_tension_factor, TargetKind::ucs, 3, 1, 20, 0.3));
  auto model = [](const std::vector<double>& p) {
    FitIteration it = granite_model({p[0], p[1], p[2]});  // the factor does nothing
    it.levers = p;
    return it;
  };
  FitStep last;
  const std::vector<FitIteration> history = fit(plan, model, last);
  ASSERT_FALSE(last.converged);
  ASSERT_EQ(last.saturated.size(), 1u);
  const std::string& why = last.saturated.front();
  EXPECT_EQ(why.rfind("ucs = ", 0), 0u) << why;
  EXPECT_NE(why.find("compressive_strength_scale = 1.5 (bounds 0.5..1.5"), std::string::npos) << why;
  EXPECT_NE(why.find("at its bound"), std::string::npos) << why;
  EXPECT_NE(why.find("shear_tension_factor"), std::string::npos) << why;
  EXPECT_NE(why.find("no response"), std::string::npos) << why;
  EXPECT_LE(history.size(), 8u);
  EXPECT_EQ(history.back().levers[1], 1.5);
}

// A first lever that turns out not to move its target hands over to the second one.
TEST(CalibrationFit, MovesOnToTheSecondLeverWhenTheFirstHasNoResponse) {
  CalibrationPlan plan;
  plan.targets = {target(TargetKind::brazilian, 8.8e6, 0.5e6)};
  plan.levers = {lever(LeverKind::fracture_energy_scale, TargetKind::brazilian, 1, 0.1, 10, 0.5),
                 lever(LeverKind::tensile_strength_scale, TargetKind::brazilian, 1, 0.3, 3, 1)};
  auto model = [](const std::vector<double>& p) {
    FitIteration it;
    it.levers = p;
    it.measured = {NAN, 10.6e6 * std::pow(p[0], 0.01) * p[1], NAN};  // G_f barely matters
    return it;
  };
  FitStep last;
  const std::vector<FitIteration> history = fit(plan, model, last);
  ASSERT_TRUE(last.converged);
  EXPECT_NE(history.back().levers[1], 1.0);  // sigma_t moved after G_f showed no response
  EXPECT_LT(std::abs(last.jacobian[1][0]), min_response);
}

TEST(CalibrationFit, RefusesAnIterationWithoutTheMeasurement) {
  CalibrationPlan plan = granite_plan();
  FitIteration it = granite_model({1, 1, 1});
  it.measured[2] = NAN;
  EXPECT_THROW(next_step(plan, {it}), std::runtime_error);
}

}  // namespace
}  // namespace rockfrac::app
