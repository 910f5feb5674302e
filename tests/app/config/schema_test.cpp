// The parameter table: completeness, consistency with the config structs, the docs.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "app/config/config_schema.h"
#include "engine/material.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

// A value of the param's type that differs from `current` and passes check_value.
ParamValue other_value(const Param& p, const ParamValue& current) {
  switch (p.type) {
    case ParamType::real: {
      const double v = std::get<double>(current);
      for (const double candidate :
           {v * 0.5, v * 0.9, v + 1e-3, v - 1e-3, p.range.min.value_or(0) + 1e-6, 0.25, 0.75})
        if (candidate != v && check_value(p, candidate).empty()) return candidate;
      break;
    }
    case ParamType::integer: {
      const auto v = std::get<std::int64_t>(current);
      for (const std::int64_t candidate : {v + 2, v - 2, v * 2})
        if (candidate != v && check_value(p, candidate).empty()) return candidate;
      break;
    }
    case ParamType::boolean:
      return !std::get<bool>(current);
    case ParamType::choice:
      for (const std::string& c : p.choices)
        if (c != std::get<std::string>(current)) return c;
      break;
    case ParamType::text:
      return std::get<std::string>(current) + "_changed";
    case ParamType::choice_list: {
      auto list = std::get<std::vector<std::string>>(current);
      for (const std::string& c : p.choices)
        if (std::find(list.begin(), list.end(), c) == list.end()) {
          list.push_back(c);
          return list;
        }
      break;
    }
  }
  ADD_FAILURE() << "no other value for " << p.key;
  return current;
}

TEST(Schema, KeysAreUniqueAndDocumented) {
  std::set<std::string> keys;
  for (const Param& p : schema()) {
    EXPECT_TRUE(keys.insert(p.key).second) << "duplicate key " << p.key;
    EXPECT_NE(p.key.find('.'), std::string::npos) << p.key << " must be inside a section";
    EXPECT_FALSE(p.doc.empty()) << p.key;
    ASSERT_FALSE(p.provenance.empty()) << p.key;
    EXPECT_EQ(p.provenance.front(), '[') << p.key;
    EXPECT_EQ(p.provenance.back(), ']') << p.key;
    if (p.type == ParamType::real) {
      EXPECT_EQ(parse_unit(p.unit).dimension, p.dimension) << p.key;
    }
  }
  // 2 scenario + 7 lattice + 12 sample + 11 polycrystal + 3 x 13 minerals + 11 solver +
  // 4 solver.crack + 12 loading + 5 stop + 13 output + 7 x 3 colour + 7 probes + 1 run.
  EXPECT_EQ(schema().size(), 145u);
}

TEST(Schema, EveryMineralPropertyIsAddressedByName) {
  for (const std::string mineral : {"feldspar", "quartz", "biotite"})
    for (const std::string property :
         {"volume_fraction", "density", "youngs_modulus", "poisson_ratio", "compressive_strength",
          "tensile_strength", "utss_b", "weibull_m", "fractured_B", "fractured_M", "damage_D1",
          "damage_D2", "fracture_energy"})
      EXPECT_NE(find_param("minerals." + mineral + "." + property), nullptr)
          << mineral << "." << property;
}

// Defaults are read from the structs, so they must be allowed values, and the default
// configuration must satisfy every rule across keys.
TEST(Schema, DefaultsAreAllowed) {
  const ScenarioConfig defaults;
  for (const Param& p : schema()) {
    if (p.key == "scenario.name") continue;  // empty until a file names it
    EXPECT_EQ(check_value(p, p.get(defaults)), "") << p.key;
  }
  for (const ConstraintViolation& v : check_constraints(defaults))
    ADD_FAILURE() << v.keys.front() << ": " << v.message;
}

TEST(Schema, DefaultsAreTheEngineDefaults) {
  const ScenarioConfig defaults;
  EXPECT_EQ(std::get<double>(find_param("minerals.quartz.youngs_modulus")->get(defaults)), 94.5e9);
  EXPECT_EQ(std::get<double>(find_param("minerals.biotite.volume_fraction")->get(defaults)), 0.1);
  EXPECT_EQ(std::get<double>(find_param("lattice.spacing")->get(defaults)), 0.4e-3);
  EXPECT_EQ(std::get<std::string>(find_param("solver.material")->get(defaults)), "elastic");
  EXPECT_EQ(std::get<std::int64_t>(find_param("polycrystal.seed")->get(defaults)), 20140808);
}

// Each accessor writes the field it reads: setting another value changes exactly that key.
TEST(Schema, EveryKeySetsItsOwnField) {
  const ScenarioConfig defaults;
  for (const Param& p : schema()) {
    ScenarioConfig c = defaults;
    const ParamValue v = other_value(p, p.get(defaults));
    p.set(c, v);
    EXPECT_EQ(p.get(c), v) << p.key;
    EXPECT_NE(c, defaults) << p.key << " did not change the configuration";
    for (const Param& q : schema())
      if (&q != &p) {
        EXPECT_EQ(q.get(c), q.get(defaults)) << "setting " << p.key << " changed " << q.key;
      }
  }
}

TEST(Schema, LiveAndRestartKeys) {
  for (const char* live : {"solver.av_alpha", "solver.av_beta", "solver.smoothing",
                           "loading.strain_rate", "output.fields", "output.frame_strain_interval",
                           "output.frame_time_interval", "output.frame_every", "colour.sxx.min",
                           "colour.damage.auto", "stop.nominal_strain", "output.overlay"})
    EXPECT_EQ(find_param(live)->reload, Reload::live) << live;
  for (const char* restart :
       {"lattice.spacing", "sample.shape", "sample.disc_diameter", "polycrystal.enabled",
        "polycrystal.seed", "minerals.quartz.compressive_strength", "minerals.biotite.density",
        "solver.material", "solver.smoothing_length_ratio", "solver.courant", "loading.test",
        "output.image_width"})
    EXPECT_EQ(find_param(restart)->reload, Reload::restart) << restart;
}

TEST(Schema, ChecksValues) {
  const Param& courant = *find_param("solver.courant");
  EXPECT_EQ(check_value(courant, 0.3), "");
  EXPECT_EQ(check_value(courant, 0.0), "out of range; allowed 0 < value <= 1");
  EXPECT_EQ(check_value(*find_param("lattice.spacing"), 11e-3),
            "out of range; allowed 0 mm < value <= 10 mm");
  EXPECT_EQ(check_value(*find_param("output.image_width"), std::int64_t{1023}),
            "must be an even number");
  EXPECT_EQ(check_value(*find_param("sample.shape"), std::string("blok")),
            "'blok' is not one of n1, disc, block, rectangle; did you mean 'block'?");
  EXPECT_EQ(check_value(*find_param("output.fields"), std::vector<std::string>{}),
            "must list at least one of damage, mineral, sxx, syy, sxy, pressure, velocity, "
            "plastic_strain");
  EXPECT_EQ(check_value(*find_param("output.fields"), std::vector<std::string>{"sxx", "sxx"}),
            "'sxx' is listed twice");
  EXPECT_EQ(check_value(*find_param("scenario.name"), std::string("a b")),
            "may only hold letters, digits, '_', '-' and '.' (it names the output folder)");
}

TEST(Schema, ConstraintsAcrossKeys) {
  auto first_message = [](const ScenarioConfig& c) {
    const auto v = check_constraints(c);
    return v.empty() ? std::string() : v.front().keys.front() + ": " + v.front().message;
  };
  ScenarioConfig c;
  c.simulation.lattice.spacing = 0.8e-3;  // 50 mm / 0.8 mm = 62.5
  EXPECT_EQ(first_message(c),
            "lattice.width: lattice.width = 50 mm is not a whole number of lattice.spacing = "
            "0.8 mm (62.5 spacings); the lattice would be 63 particles = 50.4 mm wide");
  c = ScenarioConfig{};
  c.simulation.sample.shape = SampleShape::block;
  EXPECT_EQ(first_message(c),
            "loading.test: loading.test = brazilian needs sample.shape = disc (Eq. 8 uses the disc "
            "diameter), not sample.shape = block");
  c = ScenarioConfig{};
  c.simulation.polycrystal.target_fractions[0] = 0.5;
  EXPECT_EQ(first_message(c),
            "minerals.feldspar.volume_fraction: the mineral volume fractions sum to 0.9, not 1 "
            "(minerals.feldspar.volume_fraction = 0.5, ...)");
  c = ScenarioConfig{};
  c.simulation.minerals[2].tensile_strength = 90e6;
  EXPECT_EQ(
      first_message(c),
      "minerals.biotite.tensile_strength: minerals.biotite.tensile_strength = 90 MPa must be "
      "less than minerals.biotite.compressive_strength = 80 MPa (UTSS needs alpha = sigma_t / "
      "sigma_c < 1)");
  c = ScenarioConfig{};
  c.simulation.solver.kernel_correction = KernelCorrection::bonet_lok;
  c.simulation.loading.brazilian_contact = BrazilianContact::curved_jaws;
  EXPECT_EQ(first_message(c),
            "solver.kernel_correction: solver.kernel_correction = bonet_lok does not support "
            "loading.brazilian_contact = curved_jaws (its ghost correction assumes flat "
            "platens); use none or randles_libersky, or a flat or flattened contact");
  c.simulation.loading.brazilian_contact = BrazilianContact::flattened;
  EXPECT_TRUE(check_constraints(c).empty());
  c = ScenarioConfig{};
  c.simulation.loading.test = LoadingTest::none;
  const auto v = check_constraints(c);
  ASSERT_EQ(v.size(), 2u);  // strain frames without a test; no stop criterion
  EXPECT_EQ(v[0].keys.front(), "output.frame_every");
  EXPECT_EQ(v[1].keys.front(), "stop.end_time");
  c.stop.end_time = 1e-5;
  c.output.frame_every = FrameSchedule::time;
  EXPECT_TRUE(check_constraints(c).empty());
}

TEST(Schema, NearestNameFindsMisspellings) {
  const std::vector<std::string> names = all_key_names();
  EXPECT_EQ(nearest_name("solver.av_alpah", names), "solver.av_alpha");  // transposition
  EXPECT_EQ(nearest_name("slover.av_alpha", names), "solver.av_alpha");
  EXPECT_EQ(nearest_name("lattice.spaceing", names), "lattice.spacing");  // insertion
  EXPECT_EQ(nearest_name("shema_version", names), "schema_version");      // deletion
  EXPECT_EQ(nearest_name("minerals.quartz.fractured_b", names), "minerals.quartz.fractured_B");
  EXPECT_EQ(nearest_name("completely.different", names), std::nullopt);
}

// Every model the engine registers must be selectable by name (the schema also lists
// utss_damage, which the damage model registers when it lands).
TEST(Schema, MaterialChoicesCoverTheEngineRegistry) {
  const Param& material = *find_param("solver.material");
  for (const std::string& name : material_names())
    EXPECT_NE(std::find(material.choices.begin(), material.choices.end(), name),
              material.choices.end())
        << name;
}

TEST(SchemaDocs, MatchesTheTable) {
  const std::filesystem::path file = test::source_dir() / "docs" / "scenarios.md";
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == schema_markdown())
      << file << " is out of date: regenerate it with\n  build/app/rockfrac schema --markdown > "
      << "docs/scenarios.md";
}

}  // namespace
}  // namespace rockfrac::app
