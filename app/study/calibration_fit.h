// The update rule of `rockfrac calibrate` (app/study/calibration.h; docs/materials.md §7.9):
// from the iterations so far (each one the levers' values and the measured targets), the
// levers of the next iteration, whether every target is met, and which target no lever can
// move any further.
//
// In log space, y = ln(measured), p = ln(lever value):
//   - the Jacobian J = d y / d p (targets x levers) starts diagonal-by-assignment: J[t][l] =
//     the lever's `exponent` where lever l is meant for target t, 0 elsewhere; each later
//     iteration corrects it by Broyden's rank-one update (Broyden 1965, the "good" update),
//     J += (dy - J dp) dp^T / (dp^T dp), so the cross-couplings (sigma_t moves UCS through
//     the shear channel's tension side, docs/materials.md §7.4) are learnt from the runs;
//   - each target has one active lever: the first of its levers (file order) that still
//     moves it (|J[t][l]| >= min_response) and is not at the bound it would have to cross;
//     a target out of tolerance without one is saturated (the caller stops and says why);
//   - the step solves J_active dp = r, r_t = ln(value_t / measured_t) for a target out of
//     tolerance and 0 for one within (held where it is), takes `damping` of it, caps every
//     |dp| at ln(max_step) and clamps the levers into [min, max].
// The rule is a function of the history alone, so a resumed calibration recomputes the same
// levers for every iteration it has already run.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "app/config/calibration_targets.h"

namespace rockfrac::app {

// |d ln(target) / d ln(lever)| below this counts as no response (a saturated lever).
inline constexpr double min_response = 0.05;

struct FitIteration {
  std::vector<double> levers;  // values, in CalibrationPlan::levers order
  // measured ucs, brazilian, youngs_modulus [Pa] (TargetKind order); NaN: not measured
  std::array<double, target_count> measured{NAN, NAN, NAN};
};

struct FitStep {
  std::vector<double> next;            // the levers of the next iteration
  bool converged = false;              // every target within tolerance, UCS / BTS above min
  std::vector<std::string> saturated;  // why a target cannot be reached (non-empty: stop)
  std::vector<std::vector<double>> jacobian;  // J after the history (targets x levers)
};

// Whether `measured` is within the target's tolerance.
bool within_tolerance(const CalibrationTarget& target, double measured);
// measured UCS / BTS, NaN when either is missing.
double ucs_over_brazilian(const FitIteration& it);

// The step after `history` (not empty). Throws std::runtime_error when the last iteration
// lacks the measurement of a fitted target.
FitStep next_step(const CalibrationPlan& plan, const std::vector<FitIteration>& history);

}  // namespace rockfrac::app
