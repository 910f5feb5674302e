// The shipped granites (issue 11) and discretisations (issue 10): the default ones
// (scenarios/base/granite.toml: the calibrated Lac du Bonnet granite with the tensile crack
// channel, on base/discretisation.toml's square lattice at h = 1.21 dx) and the paper preset
// (scenarios/paper/granite.toml with paper/discretisation.toml), which must put the built-in
// table of docs/materials.md §3.1 and the built-in square lattice at h = dx back exactly, so
// that the paper's study stays reproducible bit for bit.
#include <gtest/gtest.h>

#include <string>

#include "app/config/scenario.h"
#include "app/config/sweep.h"
#include "tests/materials/tensile_point.h"
#include "tests/app/support/test_support.h"
#include "tests/engine/engine_fixtures.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;

SimulationConfig load_simulation(const fs::path& relative) {
  return load_scenario(test::source_dir() / "scenarios" / relative).config.simulation;
}

// What the paper preset may change: the granite (minerals, material, crack channel) and the
// discretisation (arrangement, h/dx, Courant number). Copies those of `shipped` into `paper`.
void adopt_granite_and_discretisation(SimulationConfig& paper, const SimulationConfig& shipped) {
  paper.minerals = shipped.minerals;
  paper.solver.material = shipped.solver.material;
  paper.solver.crack = shipped.solver.crack;
  paper.lattice.arrangement = shipped.lattice.arrangement;
  paper.solver.smoothing_length_ratio = shipped.solver.smoothing_length_ratio;
  paper.solver.courant = shipped.solver.courant;
}

void expect_built_in_discretisation(const SimulationConfig& paper) {
  EXPECT_EQ(paper.lattice, LatticeConfig{});
  EXPECT_EQ(paper.solver.smoothing_length_ratio, SolverConfig{}.smoothing_length_ratio);
  EXPECT_EQ(paper.solver.courant, SolverConfig{}.courant);
}

TEST(PaperPreset, PutsTheBuiltInMineralsAndTheUtssDamageBack) {
  for (const char* file : {"paper/brazilian_disc.toml", "paper/compression_block.toml",
                           "paper/tension_plate.toml", "paper/brazilian_paper.toml"}) {
    SCOPED_TRACE(file);
    const SimulationConfig paper = load_simulation(file);
    EXPECT_EQ(paper.minerals, default_granite_minerals());
    EXPECT_EQ(paper.solver.material, "utss_damage");
    EXPECT_EQ(paper.solver.crack, CrackConfig{});
    expect_built_in_discretisation(paper);
  }
}

TEST(PaperPreset, DiffersFromTheDefaultScenarioInTheGraniteAndTheDiscretisationAlone) {
  SimulationConfig paper = load_simulation("paper/brazilian_disc.toml");
  const SimulationConfig shipped = load_simulation("base/brazilian_disc.toml");
  EXPECT_NE(paper, shipped);
  adopt_granite_and_discretisation(paper, shipped);
  EXPECT_EQ(paper, shipped);
}

// The default discretisation (docs/discretisation.md "The default discretisation"): square,
// h = 1.21 dx, C = 0.248 so that C h = 0.300 dx is the paper's step 0.3 dx.
TEST(DefaultDiscretisation, IsSquareAtOnePointTwoOneDxWithThePapersTimeStep) {
  for (const char* file : {"base/brazilian_disc.toml", "base/compression_block.toml",
                           "base/tension_plate.toml", "brazilian.toml", "n1.toml"}) {
    SCOPED_TRACE(file);
    const SimulationConfig shipped = load_simulation(file);
    EXPECT_EQ(shipped.lattice.arrangement, Arrangement::square);
    EXPECT_EQ(shipped.lattice.rotation_degrees, 0.0);
    EXPECT_EQ(shipped.solver.smoothing_length_ratio, 1.21);
    EXPECT_EQ(shipped.solver.courant, 0.248);
    EXPECT_EQ(shipped.solver.kernel_correction, SolverConfig{}.kernel_correction);
    // The engine tests' fixture for it (tests/engine/engine_fixtures.h) sets the same keys.
    SimulationConfig fixture = shipped;
    testing::kDefaultDiscretisation.apply(fixture);
    EXPECT_EQ(fixture, shipped) << "kDefaultDiscretisation differs from the shipped scenarios";
  }
}

// scripts/reproduce.sh --preset paper runs scenarios/paper/sweeps/: the same runs, rates and
// stops as the default study, on the paper's granite.
TEST(PaperPreset, SweepsRunTheDefaultStudyOnThePapersGranite) {
  for (const std::string test : {"brazilian", "ucs"}) {
    SCOPED_TRACE(test);
    const fs::path file = test + "_reproduction.toml";
    const SweepPlan paper = load_sweep(test::source_dir() / "scenarios" / "paper" / "sweeps" / file);
    const SweepPlan shipped = load_sweep(test::source_dir() / "scenarios" / "sweeps" / file);
    ASSERT_EQ(paper.runs.size(), shipped.runs.size());
    for (std::size_t k = 0; k < paper.runs.size(); ++k) {
      EXPECT_EQ(paper.runs[k].name, shipped.runs[k].name);
      SimulationConfig run = paper.runs[k].scenario.config.simulation;
      EXPECT_EQ(run.minerals, default_granite_minerals());
      EXPECT_EQ(run.solver.material, "utss_damage");
      const SimulationConfig& default_run = shipped.runs[k].scenario.config.simulation;
      expect_built_in_discretisation(run);
      adopt_granite_and_discretisation(run, default_run);
      EXPECT_EQ(run, default_run) << paper.runs[k].name;
    }
  }
}

// The calibration's levers are common factors over the three minerals (docs/materials.md §7.9):
// E x 0.8906, sigma_c x 4, sigma_t x 0.8506 of the paper's table, so the mineral order and the
// 6:3:1 mix hold by construction.
TEST(DefaultGranite, IsThePapersTableScaledByTheCalibratedFactors) {
  const SimulationConfig shipped = load_simulation("base/compression_block.toml");
  EXPECT_EQ(shipped.solver.material, "utss_tensile_damage");
  EXPECT_EQ(shipped.solver.crack.model, CrackModel::directional);
  EXPECT_EQ(shipped.solver.crack.driver, CrackDriver::stress);
  EXPECT_EQ(shipped.solver.crack.shear_tension_factor, 3.0);
  const std::vector<MineralProperties> paper = default_granite_minerals();
  ASSERT_EQ(shipped.minerals.size(), paper.size());
  for (std::size_t k = 0; k < paper.size(); ++k) {
    SCOPED_TRACE(paper[k].name);
    const MineralProperties& m = shipped.minerals[k];
    EXPECT_NEAR(m.youngs_modulus / paper[k].youngs_modulus, 0.8906, 1e-4);
    EXPECT_NEAR(m.compressive_strength / paper[k].compressive_strength, 4.0, 1e-12);
    EXPECT_NEAR(m.tensile_strength / paper[k].tensile_strength, 0.8506, 1e-4);
    EXPECT_EQ(m.fracture_energy, paper[k].fracture_energy);
    EXPECT_EQ(m.poisson_ratio, paper[k].poisson_ratio);
  }
  const MineralProperties &feldspar = shipped.minerals[0], &quartz = shipped.minerals[1],
                          &biotite = shipped.minerals[2];
  EXPECT_GT(quartz.compressive_strength, feldspar.compressive_strength);
  EXPECT_GT(feldspar.compressive_strength, biotite.compressive_strength);
  EXPECT_GT(quartz.tensile_strength, feldspar.tensile_strength);
  EXPECT_GT(feldspar.tensile_strength, biotite.tensile_strength);
}

// Issue 11 acceptance 6 for the default granite (tests/materials/tensile_crack_test.cpp checks
// the paper's table and every crack option): uniaxial tension with free sides past the end of
// the softening curve at h = 0.4 and 0.2 mm: the band w = 2h dissipates each mineral's G_f per
// unit area within 5 %, the peak is its sigma_t.
TEST(DefaultGranite, SofteningCurveDissipatesTheFractureEnergyAtTwoResolutions) {
  const SimulationConfig shipped = load_simulation("base/brazilian_disc.toml");
  for (const MineralProperties& k : shipped.minerals) {
    for (const double h : {0.4e-3, 0.2e-3}) {
      SCOPED_TRACE(k.name + ", h = " + std::to_string(h));
      ASSERT_EQ(shipped.solver.material, "utss_tensile_damage");
      const MaterialPointResult r = testing::tension_past_softening(k, h, shipped.solver.crack);
      EXPECT_NEAR(testing::peak_sxx(r), k.tensile_strength, 0.01 * k.tensile_strength);
      EXPECT_NEAR(r.rows.back().dissipation * 2.0 * h, k.fracture_energy, 0.05 * k.fracture_energy);
      EXPECT_EQ(r.rows.back().tensile_damage, 1.0);
    }
  }
}

}  // namespace
}  // namespace rockfrac::app
