// Hostile scenario input (issue 13, "Why"): every case is exit 2 with a message naming the
// file, line and key, found before any work is done and without a crash or a hang.
//   key parts     a dotted key or header of 50,000 parts (toml++ overflowed its stack)
//   nesting       brackets nested deeper than max_toml_nesting
//   file size     a scenario or include larger than max_toml_bytes
//   includes      /dev/zero, /dev/urandom, a FIFO, a directory (read for ever or blocked)
//   tables        `key = {}`, `include = {}`, `key = [..]` (accepted and ignored before)
//   --set         the same values given on the command line
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "app/cli/cli.h"
#include "app/config/scenario.h"
#include "app/config/sweep.h"
#include "engine/model.h"
#include "tests/app/support/check_refusal.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::expect_check_refuses;
using test::ScratchDir;

// A scenario that includes the fast Brazilian disc, then `extra` (TOML lines).
std::string scenario_with(const std::string& extra) {
  const fs::path base = test::source_dir() / "scenarios/fast/brazilian_fast.toml";
  return "schema_version = 1\ninclude = " + toml_quote(base.string()) + "\n" + extra;
}

std::string repeated(const std::string& part, int count, const std::string& separator) {
  std::string out;
  for (int i = 0; i < count; ++i) out += (i ? separator : "") + part;
  return out;
}

TEST(InputLimits, DottedKeyOf50000PartsIsRefusedAtItsLine) {
  ScratchDir dir;
  const fs::path file =
      dir.write("deep.toml", scenario_with("[loading]\n" + repeated("a", 50000, ".") + " = 1\n"));
  // the 65th part starts at column 2 * 64 + 1
  expect_check_refuses({file.string()},
                       {file.string() + ":4:129: error: a dotted key or table header of more "
                                        "than 64 parts"});
}

TEST(InputLimits, TableHeaderOf50000PartsIsRefused) {
  ScratchDir dir;
  const fs::path file =
      dir.write("header.toml", scenario_with("[" + repeated("\"q\"", 50000, " . ") + "]\n"));
  expect_check_refuses({file.string()}, {file.string() + ":3:", "more than 64 parts"});
}

TEST(InputLimits, KeysOfTheSchemaAndLongStringsPassTheScan) {
  // a string full of dots is not a key; 64 parts is the limit, not an error
  EXPECT_NO_THROW(check_toml_limits("a = \"" + repeated("x", 10000, ".") + "\"\n"));
  EXPECT_NO_THROW(check_toml_limits(repeated("k", 64, ".") + " = 1\n"));
  EXPECT_NO_THROW(check_toml_limits("a = '''\n" + repeated("[", 100, "") + "\n'''\n# [[[[\n"));
  EXPECT_THROW(check_toml_limits(repeated("k", 65, ".") + " = 1\n"), TomlSyntaxError);
}

// A 1 MB key, and a --set key of 50,000 parts: no edit-distance suggestion (it took minutes),
// only the key's start in the message.
TEST(InputLimits, HugeUnknownKeyIsReportedAtOnce) {
  ScratchDir dir;
  const fs::path file = dir.write("long.toml", scenario_with(std::string(1000000, 'k') + " = 1\n"));
  const auto start = std::chrono::steady_clock::now();
  expect_check_refuses({file.string()},
                       {file.string() + ":3:1: error: unknown key '" + std::string(60, 'k') +
                        "...' (1000000 characters; the keys of the table are at most"});
  const std::string parts = repeated("a", 50000, ".");
  expect_check_refuses({file.string(), "--set", parts + "=1"}, {"(99999 characters"});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

// 90,000 unknown keys (under 1 MiB): the first 100 described, the rest counted (14 s before).
TEST(InputLimits, ManyErrorsAreCountedBeyondTheFirstHundred) {
  ScratchDir dir;
  std::string keys;
  for (int i = 0; i < 90000; ++i) keys += "k" + std::to_string(i) + " = 1\n";
  const fs::path file = dir.write("many.toml", scenario_with(keys));
  expect_check_refuses({file.string()}, {file.string() + ":102:1: error: unknown key 'k99'",
                                         file.string() + ": error: 89900 more errors not shown"});
}

TEST(InputLimits, DeepNestingIsRefusedAtTheBracket) {
  ScratchDir dir;
  const fs::path file = dir.write(
      "nest.toml",
      scenario_with("output.fields = " + repeated("[", 40, "") + repeated("]", 40, "") + "\n"));
  expect_check_refuses({file.string()}, {file.string() + ":3:49: error: brackets nested 33 deep"});
}

TEST(InputLimits, FileLargerThanTheCapIsRefusedBeforeParsing) {
  ScratchDir dir;
  const fs::path file =
      dir.write("big.toml", scenario_with("# " + std::string(max_toml_bytes, 'x') + "\n"));
  expect_check_refuses({file.string()},
                       {file.string() + ": error: cannot read " + file.string(), "1 MiB"});
  const fs::path includer = dir.write("includer.toml", scenario_with("include = \"big.toml\"\n"));
  EXPECT_THROW(load_scenario(includer), ConfigError);
}

TEST(InputLimits, IncludesOfDevicesFifosAndFoldersAreRefused) {
  ScratchDir dir;
  const fs::path fifo = dir.path() / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(dir.path() / "folder.toml");
  for (const char* target : {"/dev/zero", "/dev/urandom", "fifo.toml", "folder.toml"}) {
    SCOPED_TRACE(target);
    const fs::path file =
        dir.write("inc.toml", "schema_version = 1\ninclude = " + toml_quote(target) + "\n");
    expect_check_refuses({file.string()},
                         {"error: cannot read ", "included from " + file.string() + ":2:11"});
  }
  // and as the scenario itself
  expect_check_refuses({"/dev/zero"}, {"/dev/zero: error: cannot read /dev/zero: it is not a "
                                       "regular file"});
}

TEST(InputLimits, IncludeCycleIsStillFound) {
  ScratchDir dir;
  dir.write("a.toml", "schema_version = 1\ninclude = \"b.toml\"\n");
  const fs::path b = dir.write("b.toml", "schema_version = 1\ninclude = \"a.toml\"\n");
  expect_check_refuses({b.string()}, {"include cycle: b.toml -> a.toml -> b.toml"});
}

// 30 files, each including the next twice: no cycle, but 2^30 file reads.
TEST(InputLimits, IncludeChainsAreBoundedInDepthAndCount) {
  ScratchDir dir;
  for (int i = 0; i < 30; ++i)
    dir.write("f" + std::to_string(i) + ".toml", "schema_version = 1\ninclude = [\"f" +
                                                     std::to_string(i + 1) + ".toml\", \"f" +
                                                     std::to_string(i + 1) + ".toml\"]\n");
  dir.write("f30.toml", "schema_version = 1\n");
  expect_check_refuses({(dir.path() / "f0.toml").string()},
                       {"f15.toml:2:12: error: includes nested more than 16 deep"});
  for (int i = 0; i < 8; ++i)  // 2^8 = 256 reads at depth 8, then one more
    dir.write("g" + std::to_string(i) + ".toml", "schema_version = 1\ninclude = [\"g" +
                                                     std::to_string(i + 1) + ".toml\", \"g" +
                                                     std::to_string(i + 1) + ".toml\"]\n");
  dir.write("g8.toml", "schema_version = 1\ninclude = [\"g9.toml\"]\n");
  dir.write("g9.toml", "schema_version = 1\n");
  expect_check_refuses({(dir.path() / "g0.toml").string()},
                       {"error: more than 256 included files in all"});
}

TEST(InputLimits, IncludeTableIsAnErrorNotIgnored) {
  ScratchDir dir;
  const fs::path empty = dir.write("empty.toml", "schema_version = 1\ninclude = {}\n");
  expect_check_refuses({empty.string()},
                       {empty.string() + ":2:11: error: include = {...}: expected a file name"});
  const fs::path full = dir.write("full.toml", "schema_version = 1\ninclude = {a = \"x.toml\"}\n");
  expect_check_refuses({full.string()},
                       {full.string() + ":2:", "include = {...}: expected a file"});
}

TEST(InputLimits, ValueOfTheWrongTomlTypeNamesFileLineAndKey) {
  ScratchDir dir;
  const fs::path file = dir.write("types.toml", scenario_with("[loading]\n"
                                                              "strain_rate = {}\n"
                                                              "ramp_time = {a = 1}\n"
                                                              "[stop]\n"
                                                              "end_time = [1]\n"
                                                              "max_steps = 1.5\n"
                                                              "[output]\n"
                                                              "overlay = \"yes\"\n"
                                                              "fields = {}\n"));
  const std::string f = file.string();
  expect_check_refuses(
      {f}, {f + ":4:15: error: loading.strain_rate = {...}: expected a rate", "got a table",
            f + ":5:", "loading.ramp_time = {...}: expected a time",
            f + ":7:12: error: stop.end_time = [1]: expected a time", "got an array",
            f + ":8:13: error: stop.max_steps = 1.5", f + ":10:11: error: output.overlay",
            f + ":11:10: error: output.fields = {...}"});
}

TEST(InputLimits, SectionGivenAValueIsAnError) {
  ScratchDir dir;
  const fs::path file = dir.write("section.toml", scenario_with("loading = 5\n"));
  expect_check_refuses({file.string()},
                       {file.string() + ":3:1: error: loading = 5: [loading] is a table of keys"});
}

TEST(InputLimits, EmptySectionsStayValid) {
  ScratchDir dir;
  const fs::path file =
      dir.write("empty.toml", scenario_with("stop = {}\n[output]\n[minerals.quartz]\n"));
  EXPECT_NO_THROW(load_scenario(file));
}

TEST(InputLimits, OverridesOfTheWrongTypeAreRefused) {
  const std::string base = (test::source_dir() / "scenarios/fast/brazilian_fast.toml").string();
  expect_check_refuses(
      {base, "--set", "loading.strain_rate={}"},
      {"--set loading.strain_rate={}: error: loading.strain_rate = {...}", "got a table"});
  expect_check_refuses({base, "--set", "stop.max_steps=[1]"},
                       {"--set stop.max_steps=[1]: error: stop.max_steps = [1]"});
  expect_check_refuses({base, "--set", "output.fields=" + repeated("[", 40, "")},
                       {"error: output.fields = ...: brackets nested 33 deep"});
}

TEST(InputLimits, SweepTablesOfTheWrongTypeAreRefused) {
  ScratchDir dir;
  const std::string base = (test::source_dir() / "scenarios/fast/brazilian_fast.toml").string();
  const fs::path file =
      dir.write("sweep.toml", "schema_version = 1\n[sweep]\nbase = " + toml_quote(base) +
                                  "\n[set]\nloading.strain_rate = {}\n"
                                  "[set.output]\n[vary]\nsolver.courant = {}\n");
  const std::string f = file.string();
  expect_check_refuses({f}, {f + ":5:", "loading.strain_rate = {...}: expected a rate",
                             f + ":8:", "solver.courant = {...}: expected a non-empty array"});
}

}  // namespace
}  // namespace rockfrac::app

namespace rockfrac::app {
namespace {

// The values at the ends of a key's allowed interval (just inside an open end).
std::vector<double> boundary_values(const Interval& range) {
  std::vector<double> out;
  if (range.min) out.push_back(range.min_open ? std::nextafter(*range.min, HUGE_VAL) : *range.min);
  if (range.max) out.push_back(range.max_open ? std::nextafter(*range.max, -HUGE_VAL) : *range.max);
  return out;
}

// Issue 13, acceptance point 5: no value that `rockfrac check` accepts fails at model
// building. Every end of the range of every key the model builder and the materials read
// (solver, minerals, the Weibull and classification keys, loading) on the small polycrystalline
// disc with UTSS damage: either the loader refuses it, or the specimen and the model build.
TEST(InputLimits, EveryBoundaryValueThatChecksAlsoBuilds) {
  const fs::path base = test::source_dir() / "scenarios/fast/brazilian_fast.toml";
  const std::vector<Override> polycrystalline = {parse_override("polycrystal.enabled=true"),
                                                 parse_override("solver.material=utss_damage")};
  int built = 0;
  for (const Param& p : schema()) {
    const bool engine_key = p.key.rfind("solver.", 0) == 0 || p.key.rfind("minerals.", 0) == 0 ||
                            p.key.rfind("loading.", 0) == 0 ||
                            p.key == "polycrystal.fraction_tolerance" ||
                            p.key == "polycrystal.max_classification_draws";
    if (!engine_key || (p.type != ParamType::real && p.type != ParamType::integer)) continue;
    for (const double v : boundary_values(p.range)) {
      std::ostringstream text;
      text.precision(17);
      text << v;
      const std::string value =
          p.type == ParamType::integer ? std::to_string(static_cast<std::int64_t>(v)) : text.str();
      SCOPED_TRACE(p.key + " = " + value);
      std::vector<Override> overrides = polycrystalline;
      overrides.push_back(parse_override(p.key + "=" + value));
      std::optional<LoadedScenario> scenario;
      try {
        scenario = load_scenario(base, overrides);
      } catch (const ConfigError&) {
        continue;  // refused by check: fine
      }
      const SimulationConfig& c = scenario->config.simulation;
      try {
        (void)build_model(c, build_specimen(c));
        ++built;
      } catch (const std::invalid_argument& e) {
        ADD_FAILURE() << "accepted by check, refused by the model: " << e.what();
      } catch (const std::runtime_error&) {
        // a runtime failure (e.g. fractions not met in max_classification_draws = 1), exit 1
      }
    }
  }
  EXPECT_GT(built, 50);
}

}  // namespace
}  // namespace rockfrac::app
