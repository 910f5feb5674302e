// Acceptance 5 (issue 2): a pre-stressed square in rigid rotation keeps its principal
// stresses: the Jaumann terms of docs/engine.md §3.5 rotate the stress with the body.
//
// The kinematics are prescribed (rigid rotation about the centre, positions rotated exactly
// each step, velocities set to omega x r) and the solver's own stages compute the velocity
// gradient, the stress rate and the leap-frog update. A free dynamic body cannot be used:
// a uniform pre-stress is not in equilibrium with traction-free edges. Interior particles
// (more than 2h from the edge, where the kernel sums are complete) are checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/engine/closed_form_checks.h"

namespace rockfrac {
namespace {

TEST(JaumannRate, PrestressedSquareInRigidRotationKeepsItsPrincipalStresses) {
  int checked = 0;
  EXPECT_LT(testing::rigid_rotation_principal_stress_error(checked), 0.01);
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace rockfrac
