// Scenario files: the project's scenarios, includes, overrides, the dump round trip and
// the live/restart diff.
#include "app/config/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "app/config/calibration_targets.h"
#include "app/config/sweep.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

std::vector<fs::path> scenario_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(test::source_dir() / "scenarios"))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Every file in scenarios/ loads and validates; sweeps load all their runs.
TEST(Scenarios, EveryFileLoadsAndValidates) {
  const std::vector<fs::path> files = scenario_files();
  // 4 bases, the main job, 2 x 5 rates, tension_50, 2 quasi-static, n1, 4 fast, 6 rate sweeps,
  // 4 ensemble sweeps, 2 tensile-channel presets, the Lac du Bonnet granite, 1 calibration
  // target file, the default discretisation, and the paper preset (its granite, its
  // discretisation, 3 bases, the main job, 2 sweeps).
  EXPECT_EQ(files.size(), 46u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    try {
      if (is_calibration_file(file)) {
        EXPECT_FALSE(load_calibration(file).levers.empty());
      } else if (is_sweep_file(file)) {
        // the five default rates; the reproduction sweeps add the quasi-static reference; the
        // ensembles: 8 seeds x 2 rates (paper resolution), 4 seeds x 2 rates (dx = 0.8 mm)
        const std::string stem = file.stem().string();
        const std::size_t runs = stem.starts_with("ensemble_small_") ? 8u
                                 : stem.starts_with("ensemble_")     ? 16u
                                 : stem.ends_with("_reproduction")   ? 6u
                                                                     : 5u;
        EXPECT_EQ(load_sweep(file).runs.size(), runs);
      } else {
        const LoadedScenario s = load_scenario(file);
        EXPECT_EQ(s.config.scenario.name, file.stem().string());
      }
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// The default cases of docs/engine.md §5.3: each file runs its rate with the table's
// t0 = 0.1 eps_ref / rate, raised to 2 longitudinal transits of the sample where that is
// longer (loading.ramp_transit_times, engine/config.h; 1e-15 relative) on the paper's specimen.
TEST(Scenarios, RateVariantsFollowPhysicsSection53) {
  const fs::path dir = test::source_dir() / "scenarios";
  const std::pair<const char*, double> cases[] = {
      {"1", 2.0e-4}, {"10", 2.0e-5}, {"50", 4.0e-6}, {"100", 2.0e-6}, {"200", 1.0e-6}};
  for (const auto& [rate, t0] : cases) {
    for (const std::string test : {"brazilian", "ucs"}) {
      const LoadedScenario s = load_scenario(dir / (test + "_" + rate + ".toml"));
      const SimulationConfig& sim = s.config.simulation;
      EXPECT_EQ(sim.loading.strain_rate, std::stod(rate));
      const double length = nominal_length(sim.sample, sim.lattice);
      double c_max = 0.0;
      for (const auto& m : sim.minerals) c_max = std::max(c_max, longitudinal_wave_speed(m));
      const double expected = std::max(t0, 2.0 * length / c_max);
      EXPECT_NEAR(effective_ramp_time(sim.loading, length, c_max), expected, 1e-15 * expected)
          << test << " " << rate;
      EXPECT_EQ(sim.solver.material, "utss_tensile_damage");  // the default granite, issue 11
      EXPECT_TRUE(sim.polycrystal.enabled);
      EXPECT_EQ(sim.lattice.spacing, 0.4e-3);
      EXPECT_EQ(sim.loading.test, test == "brazilian" ? LoadingTest::brazilian : LoadingTest::ucs);
      EXPECT_EQ(sim.sample.shape, test == "brazilian" ? SampleShape::disc : SampleShape::block);
    }
  }
  EXPECT_EQ(load_scenario(dir / "brazilian_quasistatic.toml").config.simulation.loading.strain_rate,
            0.1);
  EXPECT_EQ(load_scenario(dir / "ucs_quasistatic.toml").config.simulation.loading.strain_rate, 0.1);
}

// The reproduction sweeps (issue 7) run the quasi-static files' configuration first and then
// the default rate files' ones, so the study and the single files cannot drift apart.
TEST(Scenarios, ReproductionSweepsRunTheQuasiStaticAndRateFiles) {
  const fs::path dir = test::source_dir() / "scenarios";
  auto without_name = [](ScenarioConfig c) {
    c.scenario.name.clear();
    return dump_config(c);
  };
  for (const std::string test : {"brazilian", "ucs"}) {
    const SweepPlan plan = load_sweep(dir / "sweeps" / (test + "_reproduction.toml"));
    ASSERT_EQ(plan.runs.size(), 6u);
    const std::vector<std::string> files = {"quasistatic", "1", "10", "50", "100", "200"};
    for (std::size_t k = 0; k < files.size(); ++k) {
      const LoadedScenario single = load_scenario(dir / (test + "_" + files[k] + ".toml"));
      EXPECT_EQ(without_name(plan.runs[k].scenario.config), without_name(single.config))
          << test << " run " << k;
    }
  }
}

TEST(Scenarios, MainJobIsTheDiscAtTenPerSecond) {
  const LoadedScenario s = load_scenario(test::source_dir() / "scenarios" / "brazilian.toml");
  EXPECT_EQ(s.config.scenario.name, "brazilian");
  EXPECT_EQ(s.config.simulation.sample.shape, SampleShape::disc);
  EXPECT_EQ(s.config.simulation.loading.strain_rate, 10.0);
  // brazilian -> brazilian_10 -> brazilian_disc -> granite -> lac_du_bonnet (issue 11),
  // discretisation (issue 10)
  ASSERT_EQ(s.files.size(), 6u);
  EXPECT_EQ(s.files[3].filename(), "granite.toml");
  EXPECT_EQ(s.files[4].filename(), "lac_du_bonnet.toml");
  EXPECT_EQ(s.files[5].filename(), "discretisation.toml");
  EXPECT_EQ(s.config.simulation.solver.material, "utss_tensile_damage");
}

TEST(Scenarios, FastVariantsAreSmallAndElastic) {
  for (const char* name : {"brazilian_fast", "ucs_fast", "rectangle_fast"}) {
    const LoadedScenario s =
        load_scenario(test::source_dir() / "scenarios" / "fast" / (std::string(name) + ".toml"));
    EXPECT_EQ(s.config.simulation.solver.material, "elastic") << name;
    EXPECT_FALSE(s.config.simulation.polycrystal.enabled) << name;
    EXPECT_LE(s.config.output.image_width, 256) << name;
  }
}

TEST(Scenario, IncludesApplyFirstAndRecordWhereEachKeyWasSet) {
  ScratchDir dir;
  dir.write("base/common.toml", "schema_version = 1\n[solver]\nav_alpha = 0.5\nav_beta = 1.0\n");
  const fs::path top =
      dir.write("job.toml",
                "schema_version = 1\ninclude = \"base/common.toml\"\n\n[solver]\nav_beta = 1.5\n");
  const LoadedScenario s = load_scenario(top);
  EXPECT_EQ(s.config.simulation.solver.av_alpha, 0.5);  // from the base
  EXPECT_EQ(s.config.simulation.solver.av_beta, 1.5);   // the including file wins
  EXPECT_EQ(s.config.scenario.name, "job");
  EXPECT_EQ(s.origins.at("solver.av_alpha").file, (dir.path() / "base/common.toml").string());
  EXPECT_EQ(s.origins.at("solver.av_alpha").position.line, 3);
  EXPECT_EQ(s.origins.at("solver.av_beta").file, top.string());
  EXPECT_EQ(s.origins.at("solver.av_beta").position.line, 5);
  EXPECT_EQ(s.files.size(), 2u);
}

TEST(Scenario, OverridesGoThroughTheTable) {
  ScratchDir dir;
  const fs::path file = dir.write("s.toml", "schema_version = 1\n[solver]\nav_alpha = 0.5\n");
  const LoadedScenario s = load_scenario(
      file,
      {parse_override("solver.av_alpha=0.25"), parse_override("loading.strain_rate=50 /s"),
       parse_override("polycrystal.enabled=false"), parse_override("output.fields=damage,sxx"),
       parse_override("scenario.name=2024"), parse_override("sample.shape=\"disc\""),
       parse_override("lattice.spacing = \"0.5 mm\"")});
  EXPECT_EQ(s.config.simulation.solver.av_alpha, 0.25);
  EXPECT_EQ(s.config.simulation.loading.strain_rate, 50.0);
  EXPECT_FALSE(s.config.simulation.polycrystal.enabled);
  EXPECT_EQ(s.config.output.fields, (std::vector{RenderField::damage, RenderField::sxx}));
  EXPECT_EQ(s.config.scenario.name, "2024");  // a number is still a name for a text key
  EXPECT_EQ(s.config.simulation.lattice.spacing, 0.5e-3);
  EXPECT_EQ(s.origins.at("solver.av_alpha").file, "--set solver.av_alpha=0.25");
}

TEST(Scenario, ValuesWithUnitsEqualTheDefaultsExactly) {
  ScratchDir dir;
  const fs::path file = dir.write(
      "s.toml",
      "schema_version = 1\n[scenario]\nname = \"x\"\n[lattice]\nspacing = \"0.4 mm\"\n"
      "[sample]\ndisc_centre_y = \"50.2 mm\"\n[minerals.feldspar]\nyoungs_modulus = \"69 GPa\"\n"
      "compressive_strength = \"160 MPa\"\ndensity = \"2.63 g/cm^3\"\n");
  ScenarioConfig expected;
  expected.scenario.name = "x";
  EXPECT_TRUE(diff_configs(expected, load_scenario(file).config).empty());
}

// --dump-config output loads back to the identical configuration, for every project
// scenario and for a configuration where every key differs from its default.
TEST(Scenario, DumpLoadsBackToTheIdenticalConfiguration) {
  ScratchDir dir;
  for (const fs::path& file : scenario_files()) {
    if (is_sweep_file(file) || is_calibration_file(file)) continue;
    const ScenarioConfig original = load_scenario(file).config;
    const std::string dumped = dump_config(original, {"from " + file.string()});
    const ScenarioConfig reloaded = load_scenario(dir.write("dump.toml", dumped)).config;
    EXPECT_TRUE(reloaded == original) << file;
    EXPECT_EQ(dump_config(reloaded, {"from " + file.string()}), dumped) << file;
  }
}

TEST(Scenario, DumpRoundTripsValuesThatNeedAllDigits) {
  ScratchDir dir;
  ScenarioConfig c;
  c.scenario.name = "digits";
  c.scenario.description = "quotes \" and \\ backslashes\tand a tab";
  c.simulation.lattice.spacing = (0.1 + 0.2) * 1e-3;  // 3.0000000000000004e-4 m: 17 digits
  c.simulation.lattice.width = c.simulation.lattice.spacing * 125;
  c.simulation.lattice.height = c.simulation.lattice.spacing * 250;
  c.simulation.sample.shape = SampleShape::n1;
  c.simulation.loading.test = LoadingTest::ucs;
  c.simulation.minerals[1].youngs_modulus = 94.5e9 * (1 + 1e-15);
  c.simulation.solver.av_alpha = 1.0 / 3.0;
  c.simulation.polycrystal.seed = 9000000000000000000ull;
  c.output.colour[static_cast<int>(RenderField::sxx)] = {false, -123.456789e6, 1e-300};
  ASSERT_TRUE(check_constraints(c).empty());
  const ScenarioConfig reloaded = load_scenario(dir.write("d.toml", dump_config(c))).config;
  EXPECT_TRUE(reloaded == c);
  EXPECT_TRUE(diff_configs(c, reloaded).empty());
}

TEST(ConfigDiff, ClassifiesLiveAndRestartKeys) {
  ScenarioConfig before;
  before.scenario.name = "a";
  EXPECT_TRUE(diff_configs(before, before).empty());

  ScenarioConfig live = before;
  live.simulation.loading.strain_rate = 50.0;
  live.simulation.solver.av_alpha = 0.5;
  live.output.fields = {RenderField::sxx};
  live.output.colour[static_cast<int>(RenderField::sxx)].automatic = false;
  const ConfigDiff d = diff_configs(before, live);
  ASSERT_EQ(d.changes.size(), 4u);
  EXPECT_FALSE(d.needs_restart());
  EXPECT_EQ(d.live_changes().size(), 4u);
  // In table order, with the values as a user writes them.
  EXPECT_EQ(d.changes[0].key, "solver.av_alpha");
  EXPECT_EQ(d.changes[1].key, "loading.strain_rate");
  EXPECT_EQ(d.changes[1].before, "10 /s");
  EXPECT_EQ(d.changes[1].after, "50 /s");
  EXPECT_EQ(d.changes[2].key, "output.fields");
  EXPECT_EQ(d.changes[2].after, "sxx");
  EXPECT_EQ(d.changes[3].key, "colour.sxx.auto");

  ScenarioConfig restart = live;
  restart.simulation.minerals[1].compressive_strength = 220e6;
  restart.simulation.lattice.spacing = 0.5e-3;
  const ConfigDiff r = diff_configs(before, restart);
  EXPECT_TRUE(r.needs_restart());
  ASSERT_EQ(r.restart_changes().size(), 2u);
  EXPECT_EQ(r.restart_changes()[0].key, "lattice.spacing");
  EXPECT_EQ(r.restart_changes()[1].key, "minerals.quartz.compressive_strength");
  EXPECT_EQ(r.restart_changes()[1].before, "200 MPa");
  EXPECT_EQ(r.restart_changes()[1].after, "220 MPa");
  EXPECT_EQ(r.live_changes().size(), 4u);
}

// What hot reload does: re-parse the edited file and diff it against the running one.
TEST(ConfigDiff, ReloadedFileDiffsAgainstTheRunningOne) {
  ScratchDir dir;
  const fs::path file = dir.write("s.toml", "schema_version = 1\n[solver]\nav_alpha = 1.0\n");
  const LoadedScenario running = load_scenario(file);
  dir.write("s.toml", "schema_version = 1\n[solver]\nav_alpha = 0.3\nsmoothing = 0.02\n");
  const ConfigDiff live = diff_configs(running.config, load_scenario(file).config);
  EXPECT_EQ(live.changes.size(), 2u);
  EXPECT_FALSE(live.needs_restart());
  dir.write("s.toml", "schema_version = 1\n[solver]\nav_alpha = 0.3\ncourant = 0.2\n");
  const ConfigDiff restart = diff_configs(running.config, load_scenario(file).config);
  EXPECT_TRUE(restart.needs_restart());
  EXPECT_EQ(restart.restart_changes().front().key, "solver.courant");
  dir.write("s.toml", "schema_version = 1\n[solver]\nav_alpha = -1\n");
  EXPECT_THROW(load_scenario(file), ConfigError);  // the running config stays in use
}

}  // namespace
}  // namespace rockfrac::app
