// Target files of `rockfrac calibrate` (app/config/calibration_targets.h): the shipped Lac du
// Bonnet file, and errors that name the file, line, key and what is allowed.
#include "app/config/calibration_targets.h"

#include <gtest/gtest.h>

#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

TEST(CalibrationTargets, TheLacDuBonnetFileHoldsTheTargetsOfIssue11) {
  const CalibrationPlan plan =
      load_calibration(test::source_dir() / "scenarios" / "targets" / "lac_du_bonnet.toml");
  EXPECT_EQ(plan.name, "lac_du_bonnet");
  ASSERT_EQ(plan.targets.size(), 3u);
  EXPECT_EQ(plan.targets[0].kind, TargetKind::ucs);
  EXPECT_EQ(plan.targets[0].value, 200e6);
  EXPECT_EQ(plan.targets[0].tolerance, 30e6);
  EXPECT_NE(plan.targets[0].source.find("Martin and Chandler 1994"), std::string::npos);
  EXPECT_EQ(plan.targets[1].value, 8.8e6);
  EXPECT_EQ(plan.targets[1].tolerance, 1.5e6);
  EXPECT_EQ(plan.targets[2].value, 66.5e9);
  EXPECT_NEAR(plan.targets[2].tolerance, 6.65e9, 1);
  EXPECT_EQ(plan.poisson_ratio, 0.31);
  EXPECT_EQ(plan.min_ucs_over_brazilian, 15);
  EXPECT_EQ(plan.ucs_scenario.filename(), "ucs_1_tensile.toml");
  EXPECT_EQ(plan.brazilian_scenario.filename(), "brazilian_1_tensile.toml");
  ASSERT_EQ(plan.set.size(), 2u);
  EXPECT_EQ(plan.set[0].key, "lattice.spacing");
  ASSERT_EQ(plan.levers.size(), 5u);
  EXPECT_EQ(plan.levers[1].kind, LeverKind::compressive_strength_scale);
  EXPECT_EQ(plan.levers[1].target, TargetKind::ucs);
  EXPECT_EQ(plan.levers[2].kind, LeverKind::shear_tension_factor);
  EXPECT_EQ(plan.levers[2].start, 3.0);
  EXPECT_EQ(lever_mineral_key(LeverKind::fracture_energy_scale), "fracture_energy");
}

std::string errors_of(const fs::path& file) {
  try {
    load_calibration(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string header =
    "schema_version = 1\n"
    "[calibration]\n"
    "ucs = \"ucs.toml\"\n"
    "brazilian = \"disc.toml\"\n";

TEST(CalibrationTargets, ErrorsNameTheFileLineKeyAndAllowedValues) {
  ScratchDir dir;
  dir.write("ucs.toml", "schema_version = 1\n");
  dir.write("disc.toml", "schema_version = 1\n");
  const fs::path file = dir.write("t.toml", header +
                                                "max_iterations = 0\n"                    // 5
                                                "damping = 2\n"                           // 6
                                                "[set]\n"                                 // 7
                                                "lattice.spaceing = \"1 mm\"\n"           // 8
                                                "[targets.ucs]\n"                         // 9
                                                "value = \"200 mm\"\n"                    // 10
                                                "tolerance = \"30 MPa\"\n"                // 11
                                                "[targets.brazilian]\n"                   // 12
                                                "value = \"8.8 MPa\"\n"                   // 13
                                                "[targets.stiffness]\n"                   // 14
                                                "value = 1\n"                             // 15
                                                "[parameters.compressive_strength_scale]\n"  // 16
                                                "target = \"ucs\"\n"                      // 17
                                                "start = 3\nmin = 0.5\nmax = 2\n"         // 18-20
                                                "[parameters.tensile_scale]\n"            // 21
                                                "target = \"brazilian\"\n");              // 22
  const std::string e = errors_of(file);
  const std::string f = file.string();
  for (const std::string& expected :
       {f + ":5:18: error: calibration.max_iterations = 0: expected an integer, 1 <= value <= 100",
        f + ":6:11: error: calibration.damping = 2: expected a number, 0 < value <= 1",
        f + ":8:9: error: [set] unknown key 'lattice.spaceing'; did you mean 'lattice.spacing'?",
        f + ":10:9: error: targets.ucs.value = \"200 mm\": '200 mm' is a length, not a stress",
        f + ":13:1: error: targets.brazilian: give one of tolerance (a stress) or "
            "relative_tolerance (0 < value <= 1)",
        f + ":15:1: error: unknown target 'stiffness'",
        f + ":17:1: error: parameters.compressive_strength_scale: expected min <= start <= max, "
            "got 0.5, 3, 2",
        f + ":22:1: error: unknown parameter 'tensile_scale'; allowed: youngs_modulus_scale, "})
    EXPECT_NE(e.find(expected), std::string::npos) << expected << "\n---\n" << e;
}

TEST(CalibrationTargets, ATargetNeedsALeverAndALeverAFittedTarget) {
  ScratchDir dir;
  dir.write("ucs.toml", "schema_version = 1\n");
  dir.write("disc.toml", "schema_version = 1\n");
  const fs::path file = dir.write("t.toml", header +
                                                "[targets.ucs]\nvalue = \"200 MPa\"\n"
                                                "relative_tolerance = 0.1\n"
                                                "[parameters.youngs_modulus_scale]\n"
                                                "target = \"youngs_modulus\"\n"
                                                "start = 1\nmin = 0.5\nmax = 2\n");
  const std::string e = errors_of(file);
  EXPECT_NE(e.find(":9:10: error: parameters.youngs_modulus_scale.target: expected the name of "
                   "a fitted target of this file"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("error: target ucs has no [parameters.NAME] with target = \"ucs\""),
            std::string::npos)
      << e;
}

// The tests' scenarios are loaded with [set]; their errors point into them, with a note.
TEST(CalibrationTargets, TheTestScenariosMustLoad) {
  ScratchDir dir;
  dir.write("ucs.toml", "schema_version = 1\n[lattice]\nspacing = \"-1 mm\"\n");
  const fs::path file = dir.write("t.toml", header +
                                                "[targets.ucs]\nvalue = \"200 MPa\"\n"
                                                "tolerance = \"30 MPa\"\n"
                                                "[parameters.compressive_strength_scale]\n"
                                                "target = \"ucs\"\n"
                                                "start = 1\nmin = 0.5\nmax = 2\n");
  const std::string e = errors_of(file);
  EXPECT_NE(e.find("ucs.toml:3:11: error: lattice.spacing"), std::string::npos) << e;
  EXPECT_NE(e.find("note: scenario calibration.ucs of " + file.string() + ":3:7"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("cannot read " + (dir.path() / "disc.toml").string()), std::string::npos) << e;
}

}  // namespace
}  // namespace rockfrac::app
