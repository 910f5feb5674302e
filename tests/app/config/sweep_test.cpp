// Sweep files: product and zip of value lists, run names, validation through the table.
#include "app/config/sweep.h"

#include <gtest/gtest.h>

#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

const char* base_scenario = "schema_version = 1\n[scenario]\nname = \"disc\"\n";

std::string messages(const ConfigError& e) { return e.what(); }

TEST(Sweep, TheProjectRateSweepsCoverTheDefaultRates) {
  const SweepPlan plan =
      load_sweep(test::source_dir() / "scenarios" / "sweeps" / "brazilian_rates.toml");
  ASSERT_EQ(plan.runs.size(), 5u);
  const double rates[] = {1, 10, 50, 100, 200};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(plan.runs[i].scenario.config.simulation.loading.strain_rate, rates[i]);
    EXPECT_EQ(plan.runs[i].scenario.config.scenario.name, plan.runs[i].name);
  }
  EXPECT_EQ(plan.runs[0].name, "brazilian_1");
  EXPECT_EQ(plan.runs[4].name, "brazilian_200");
  EXPECT_EQ(plan.runs[0].scenario.config.simulation.solver.material, "utss_tensile_damage");
}

TEST(Sweep, ProductOfListsWithSetValues) {
  ScratchDir dir;
  dir.write("base.toml", base_scenario);
  const fs::path file = dir.write("s.toml", R"(schema_version = 1
[sweep]
base = "base.toml"
[set]
output.fields = ["damage"]
[vary]
loading.strain_rate = ["1 /s", "50 /s"]
polycrystal.seed = [7, 8, 9]
)");
  const SweepPlan plan = load_sweep(file);
  EXPECT_EQ(plan.name, "s");
  ASSERT_EQ(plan.runs.size(), 6u);  // 2 x 3, the last list fastest
  EXPECT_EQ(plan.runs[0].name, "disc_strain_rate_1_seed_7");
  EXPECT_EQ(plan.runs[1].name, "disc_strain_rate_1_seed_8");
  EXPECT_EQ(plan.runs[3].name, "disc_strain_rate_50_seed_7");
  EXPECT_EQ(plan.runs[5].scenario.config.simulation.polycrystal.seed, 9u);
  EXPECT_EQ(plan.runs[5].scenario.config.simulation.loading.strain_rate, 50.0);
  EXPECT_EQ(plan.runs[5].scenario.config.output.fields, std::vector{RenderField::damage});
  EXPECT_EQ(plan.runs[5].varied.size(), 2u);
  EXPECT_EQ(plan.runs[5].varied[0].second, "50 /s");
}

TEST(Sweep, ZipTakesListsTogetherAndNamesRunsFromTheTemplate) {
  ScratchDir dir;
  dir.write("base.toml", base_scenario);
  const fs::path file = dir.write("s.toml", R"(schema_version = 1
[sweep]
name = "pairs"
base = "base.toml"
mode = "zip"
run_name = "r{index}_{loading.strain_rate}_{sample.disc_diameter}mm"
[vary]
loading.strain_rate = ["0.1 /s", "200 /s"]
sample.disc_diameter = ["40 mm", "50 mm"]
)");
  const SweepPlan plan = load_sweep(file, {parse_override("solver.av_alpha=0.5")});
  ASSERT_EQ(plan.runs.size(), 2u);
  EXPECT_EQ(plan.runs[0].name, "r1_0.1_40mm");
  EXPECT_EQ(plan.runs[1].name, "r2_200_50mm");
  EXPECT_EQ(plan.runs[1].scenario.config.simulation.sample.disc_diameter, 50e-3);
  EXPECT_EQ(plan.runs[1].scenario.config.simulation.solver.av_alpha, 0.5);  // --set on every run
}

TEST(Sweep, ErrorsNameTheSweepFileAndLine) {
  ScratchDir dir;
  dir.write("base.toml", base_scenario);
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"schema_version = 1\n[sweep]\nbase = \"base.toml\"\n[vary]\nloading.strain_rate = [\"1 "
       "/s\", \"fast\"]\n",
       "s.toml:5:32: error: [vary] loading.strain_rate = \"fast\": 'fast' does not start with a "
       "number"},
      {"schema_version = 1\n[sweep]\nbase = \"base.toml\"\n[vary]\nloading.strain_rat = [1]\n",
       "s.toml:5:9: error: [vary] unknown key 'loading.strain_rat'; did you mean "
       "'loading.strain_rate'?"},
      {"schema_version = 1\n[sweep]\nbase = \"base.toml\"\nmood = "
       "\"zip\"\n[vary]\npolycrystal.seed = [1]\n",
       "s.toml:4:1: error: unknown key 'sweep.mood' in a sweep file; did you mean 'sweep.mode'?"},
      {"schema_version = 1\n[sweep]\nbase = \"base.toml\"\nrun_name = "
       "\"same\"\n[vary]\npolycrystal.seed = [1, 2]\n",
       "s.toml:4:12: error: runs 1 and 2 are both named 'same'"},
      {"schema_version = 1\n[sweep]\nbase = \"base.toml\"\nmode = "
       "\"zip\"\n[vary]\npolycrystal.seed = [1, 2]\nloading.strain_rate = [1]\n",
       "s.toml:7:9: error: sweep.mode = \"zip\" needs lists of equal length: loading.strain_rate "
       "has 1 "
       "value, polycrystal.seed has 2"},
      {"schema_version = 1\n[sweep]\nbase = \"missing.toml\"\n[vary]\npolycrystal.seed = [1]\n",
       "missing.toml: error: cannot read"},
      {"schema_version = 1\n[vary]\npolycrystal.seed = [1]\n",
       "s.toml: error: missing required key 'sweep.base'"},
      {"schema_version = 1\n[sweep]\nbase = \"base.toml\"\n[vary]\nsample.shape = [\"disc\", "
       "\"block\"]\n",
       "s.toml:5:25: error: loading.test = brazilian needs sample.shape = disc"},
      {"schema_version = 1\n[sweep]\nbase = \"base.toml\"\n[vary]\npolycrystal.seed = 3\n",
       "s.toml:5:20: error: [vary] polycrystal.seed = 3: expected a non-empty array"},
  };
  for (const Case& c : cases) {
    const fs::path file = dir.write("s.toml", c.text);
    try {
      load_sweep(file);
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const ConfigError& e) {
      EXPECT_NE(messages(e).find(c.expected), std::string::npos)
          << "expected: " << c.expected << "\ngot: " << messages(e);
    }
  }
}

}  // namespace
}  // namespace rockfrac::app
