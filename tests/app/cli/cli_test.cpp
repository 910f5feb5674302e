// The rockfrac command line: malformed scenarios through `rockfrac check`, and every
// command's arguments, help, hooks and exit codes.
#include "app/cli/cli.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "app/cli/options.h"
#include "app/config/config_schema.h"
#include "tests/app/support/test_support.h"

namespace rockfrac::app {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

using test::CliResult;
using test::run_rockfrac;

struct MalformedCase {
  const char* name;
  // Files to write; the first is the one checked (none: check a missing file).
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> extra_args;
  // Substrings of stderr, in order of appearance: file:line:column, key, value, allowed.
  std::vector<std::string> expected;
};

const std::string header = "schema_version = 1\n";

const std::vector<MalformedCase>& malformed_cases() {
  static const std::vector<MalformedCase> cases = {
      {"bad TOML syntax",
       {{"bad.toml", header + "[solver\nav_alpha = 1\n"}},
       {},
       {"/bad.toml:2:8: error: TOML syntax error: Error while parsing table header: expected ']'"}},
      {"unknown key",
       {{"bad.toml", header + "[solver]\nfoo_bar_baz = 1\n"}},
       {},
       {"/bad.toml:3:1: error: unknown key 'solver.foo_bar_baz'; the keys of [solver] are "
        "material, smoothing_length_ratio, courant"}},
      {"misspelled key",
       {{"bad.toml", header + "[solver]\nav_alpah = 1\n"}},
       {},
       {"/bad.toml:3:1: error: unknown key 'solver.av_alpah'; did you mean 'solver.av_alpha'?"}},
      {"misspelled section",
       {{"bad.toml", header + "[slover]\nav_alpha = 1\n"}},
       {},
       {"/bad.toml:3:1: error: unknown key 'slover.av_alpha'; did you mean 'solver.av_alpha'?"}},
      {"key in the wrong section",
       {{"bad.toml", header + "[solver]\nstrain_rate = 5\n"}},
       {},
       {"/bad.toml:3:1: error: unknown key 'solver.strain_rate'; did you mean "
        "'loading.strain_rate'?"}},
      {"misspelled mineral",
       {{"bad.toml", header + "[minerals.qartz]\ndensity = 2650\n"}},
       {},
       {"/bad.toml:3:1: error: unknown key 'minerals.qartz.density': 'qartz' is not a mineral of "
        "the table (feldspar, quartz, biotite); did you mean 'quartz'?"}},
      {"wrong type: string for a boolean",
       {{"bad.toml", header + "[polycrystal]\nenabled = \"yes\"\n"}},
       {},
       {"/bad.toml:3:11: error: polycrystal.enabled = \"yes\": expected true or false, got a "
        "string"}},
      {"wrong type: float for an integer",
       {{"bad.toml", header + "[output]\nimage_width = 1024.5\n"}},
       {},
       {"/bad.toml:3:15: error: output.image_width = 1024.5: expected an even integer, 16 <= "
        "value <= 8192, got a floating-point number"}},
      {"wrong type: array for a quantity",
       {{"bad.toml", header + "[lattice]\nspacing = [1]\n"}},
       {},
       {"/bad.toml:3:11: error: lattice.spacing = [1]: expected a length (units m, cm, mm, um; a "
        "plain number is in m), 0 mm < value <= 10 mm, got an array"}},
      {"bad unit",
       {{"bad.toml", header + "[lattice]\nspacing = \"0.4 mmm\"\n"}},
       {},
       {"/bad.toml:3:11: error: lattice.spacing = \"0.4 mmm\": unknown unit 'mmm'; "
        "lattice.spacing takes a length (units m, cm, mm, um; a plain number is in m), 0 mm < "
        "value <= 10 mm"}},
      {"wrong dimension",
       {{"bad.toml", header + "[lattice]\nspacing = \"0.4 GPa\"\n"}},
       {},
       {"/bad.toml:3:11: error: lattice.spacing = \"0.4 GPa\": '0.4 GPa' is a stress, not a "
        "length; lattice.spacing takes a length (units m, cm, mm, um"}},
      {"unit on a dimensionless key",
       {{"bad.toml", header + "[solver]\ncourant = \"0.3 s\"\n"}},
       {},
       {"/bad.toml:3:11: error: solver.courant = \"0.3 s\": '0.3 s' is a time, not a "
        "dimensionless number"}},
      {"out of range",
       {{"bad.toml", header + "[solver]\ncourant = 1.5\n"}},
       {},
       {"/bad.toml:3:11: error: solver.courant = 1.5: out of range; allowed 0 < value <= 1"}},
      {"negative length",
       {{"bad.toml", header + "[sample]\ndisc_diameter = \"-50 mm\"\n"}},
       {},
       {"/bad.toml:3:17: error: sample.disc_diameter = \"-50 mm\": out of range; allowed 0 mm < "
        "value <= 1000 mm"}},
      {"not finite",
       {{"bad.toml", header + "[lattice]\nspacing = inf\n"}},
       {},
       {"/bad.toml:3:11: error: lattice.spacing = inf: must be a finite number"}},
      {"odd image size",
       {{"bad.toml", header + "[output]\nimage_width = 1023\n"}},
       {},
       {"/bad.toml:3:15: error: output.image_width = 1023: must be an even number"}},
      {"bad enum value",
       {{"bad.toml", header + "[sample]\nshape = \"disk\"\n"}},
       {},
       {"/bad.toml:3:9: error: sample.shape = \"disk\": 'disk' is not one of n1, disc, block, "
        "rectangle; did you mean 'disc'?"}},
      {"bad item in a list",
       {{"bad.toml", header + "[output]\nfields = [\"damage\", \"stress\"]\n"}},
       {},
       {"/bad.toml:3:10: error: output.fields = [\"damage\", \"stress\"]: 'stress' is not one of "
        "damage, mineral, sxx"}},
      {"missing required key",
       {{"bad.toml", "[solver]\nav_alpha = 1\n"}},
       {},
       {"/bad.toml: error: missing required key 'schema_version'; every scenario file states "
        "schema_version = 1"}},
      {"unsupported schema version",
       {{"bad.toml", "schema_version = 2\n"}},
       {},
       {"/bad.toml:1:18: error: schema_version = 2 is not supported; this rockfrac reads "
        "schema_version = 1"}},
      {"empty file",
       {{"bad.toml", ""}},
       {},
       {"/bad.toml: error: missing required key 'schema_version'"}},
      {"binary garbage",
       {{"bad.toml", std::string("\x00\xff\xfe\x01garbage\x89PNG\r\n", 16)}},
       {},
       {"/bad.toml:1:1: error: TOML syntax error: Encountered invalid utf-8 sequence"}},
      {"duplicate key",
       {{"bad.toml", header + "[solver]\nav_alpha = 1\nav_alpha = 2\n"}},
       {},
       {"/bad.toml:4:", "error: TOML syntax error: ",
        "cannot redefine existing integer 'av_alpha'"}},
      {"include cycle",
       {{"a.toml", header + "include = \"b.toml\"\n"},
        {"b.toml", header + "include = \"a.toml\"\n"}},
       {},
       {"/b.toml:2:11: error: include cycle: a.toml -> b.toml -> a.toml", "note: included from ",
        "/a.toml:2:11"}},
      {"missing include",
       {{"bad.toml", header + "include = \"nope.toml\"\n"}},
       {},
       {"/nope.toml: error: cannot read ", "/nope.toml: it does not exist", "note: included from ",
        "/bad.toml:2:11"}},
      {"error inside an included file",
       {{"bad.toml", header + "include = [\"base.toml\"]\n"},
        {"base.toml", header + "[solver]\ncourant = 2\n"}},
       {},
       {"/base.toml:3:11: error: solver.courant = 2: out of range; allowed 0 < value <= 1",
        "note: included from ", "/bad.toml:2:12"}},
      {"include of a number",
       {{"bad.toml", header + "include = 5\n"}},
       {},
       {"/bad.toml:2:11: error: include = 5: expected a file name or an array of file names"}},
      {"rule across keys",
       {{"bad.toml", header + "[sample]\nshape = \"block\"\n"}},
       {},
       {"/bad.toml:3:1: error: loading.test = brazilian needs sample.shape = disc (Eq. 8 uses the "
        "disc diameter), not sample.shape = block"}},
      {"fractions do not sum to one",
       {{"bad.toml", header + "[minerals.feldspar]\nvolume_fraction = 0.5\n"}},
       {},
       {"/bad.toml:3:1: error: the mineral volume fractions sum to 0.9", ", not 1"}},
      {"every error of a file at once",
       {{"bad.toml", header + "[solver]\ncourant = 0\nav_beta = -1\n"}},
       {},
       {"/bad.toml:3:11: error: solver.courant = 0: out of range",
        "/bad.toml:4:11: error: solver.av_beta = -1: out of range; allowed 0 <= value <= 20"}},
      {"crack check interval of zero steps",
       {{"bad.toml", header + "[probes]\ncrack_check_every = 0\n"}},
       {},
       {"/bad.toml:3:21: error: probes.crack_check_every = 0: out of range; allowed 1 <= value "
        "<= 1000000000"}},
      {"negative checkpoint interval",
       {{"bad.toml", header + "[output]\ncheckpoint_minutes = -1\n"}},
       {},
       {"/bad.toml:3:22: error: output.checkpoint_minutes = -1: out of range; allowed 0 <= "
        "value <= 1e6"}},
      {"overlay on a frame too small for it",
       {{"bad.toml", header + "[output]\noverlay = true\nimage_width = 256\n"}},
       {},
       {"/bad.toml:3:1: error: output.overlay = true needs frames of at least 400 x 320 px, not "
        "256 x 1024; set output.overlay = false or enlarge output.image_width / image_height"}},
      {"no such file", {}, {}, {"/none.toml: error: cannot read ", "it does not exist"}},
      {"bad --set syntax",
       {{"ok.toml", header}},
       {"--set", "solver.av_alpha"},
       {"--set solver.av_alpha: error: expected --set key=value"}},
      {"--set unknown key",
       {{"ok.toml", header}},
       {"--set", "solver.av_alpah=1"},
       {"--set solver.av_alpah=1: error: unknown key 'solver.av_alpah'; did you mean "
        "'solver.av_alpha'?"}},
      {"--set bad value",
       {{"ok.toml", header}},
       {"--set", "loading.strain_rate=fast"},
       {"--set loading.strain_rate=fast: error: loading.strain_rate = \"fast\": 'fast' does not "
        "start with a number; loading.strain_rate takes a rate (units 1/s, /s, Hz"}},
  };
  return cases;
}

// Acceptance 1: each malformed input exits with 2 and a message naming the file, line,
// column, key, value and what is allowed.
TEST(CliCheck, RejectsMalformedScenariosWithPreciseMessages) {
  EXPECT_GE(malformed_cases().size(), 15u);
  for (const MalformedCase& c : malformed_cases()) {
    SCOPED_TRACE(c.name);
    ScratchDir dir;
    fs::path checked = dir.path() / "none.toml";
    for (std::size_t i = 0; i < c.files.size(); ++i) {
      const fs::path written = dir.write(c.files[i].first, c.files[i].second);
      if (i == 0) checked = written;
    }
    std::vector<std::string> args = {"check", checked.string()};
    args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
    const CliResult r = run_rockfrac(args);
    EXPECT_EQ(r.code, exit_usage);
    EXPECT_EQ(r.out, "");
    std::size_t from = 0;
    for (const std::string& part : c.expected) {
      const std::size_t at = r.err.find(part, from);
      EXPECT_NE(at, std::string::npos) << "missing: " << part << "\nstderr:\n" << r.err;
      if (at != std::string::npos) from = at + part.size();
    }
  }
}

TEST(CliCheck, PrintsTheResolvedSummary) {
  const fs::path file = test::source_dir() / "scenarios" / "brazilian.toml";
  const CliResult r = run_rockfrac({"check", file.string()});
  EXPECT_EQ(r.code, exit_ok) << r.err;
  EXPECT_EQ(r.err, "");
  // 12281 particles in the disc on the default square lattice (the paper's count, docs/specimen.md
  // §7; 12277 on the hexagonal lattice); v0 = 10 /s * 50 mm / 2 = 0.25 m/s;
  // t0 = max(0.1 * 2e-3 / 10, 2 * 50 mm / 6458 m/s) = max(2e-5, 1.55e-5) s; frames every
  // 2e-5 strain up to 6e-3: 300.
  for (const char* part : {"scenario 'brazilian'",
                           "square lattice 125 x 250 at dx = 0.4 mm, h = 1.21 dx = "
                           "0.484 mm, Courant number 0.248; 12281 particles",
                           "v0 = rate L / 2 = 0.25 m/s",
                           "t0 = max(0.1 eps_ref / rate, ramp_transit_times L / c_max) = 2e-5 s",
                           "(300 frames to the stop strain)",
                           "material:  utss_tensile_damage", ": valid\n"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << "\n" << r.out;
}

TEST(CliCheck, ValidatesSweepFiles) {
  const fs::path file = test::source_dir() / "scenarios" / "sweeps" / "ucs_rates.toml";
  const CliResult r = run_rockfrac({"check", file.string()});
  EXPECT_EQ(r.code, exit_ok) << r.err;
  EXPECT_NE(r.out.find("sweep 'ucs_rates': 5 runs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  ucs_200: loading.strain_rate = 200 /s;"), std::string::npos) << r.out;
}

// A calibration target file is checked as `rockfrac calibrate` would load it: its targets,
// levers and the two scenarios with [set] applied; a bad key names the file and line.
TEST(CliCheck, ValidatesCalibrationTargetFiles) {
  const fs::path file = test::source_dir() / "scenarios" / "targets" / "lac_du_bonnet.toml";
  CliResult r = run_rockfrac({"check", file.string()});
  EXPECT_EQ(r.code, exit_ok) << r.err;
  for (const char* part : {"calibration 'lac_du_bonnet': ucs ", "  set lattice.spacing = ",
                           "  target ucs = 200 +- 30 MPa (Martin and Chandler 1994",
                           "  target youngs_modulus = 66.5 +- 6.65 GPa",
                           "  lever compressive_strength_scale for ucs: start 1, in [0.5, 5]",
                           ": valid\n"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << "\n" << r.out;
  r = run_rockfrac({"check", file.string(), "--set", "loading.strain_rate=2"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("takes its scenario keys from its [set]"), std::string::npos) << r.err;

  test::ScratchDir dir;
  const fs::path bad = dir.write("bad.toml", "schema_version = 1\n[calibration]\nucs = \"nope.toml\"\n");
  r = run_rockfrac({"check", bad.string()});
  EXPECT_NE(r.code, exit_ok);
  EXPECT_NE(r.err.find("bad.toml"), std::string::npos) << r.err;
}

TEST(Cli, VersionAndHelpOnEveryCommand) {
  CliResult r = run_rockfrac({"--version"});
  EXPECT_EQ(r.code, exit_ok);
  EXPECT_EQ(r.out, "rockfrac 0.1.0 (scenario schema_version 1)\n");
  r = run_rockfrac({"--help"});
  EXPECT_EQ(r.code, exit_ok);
  for (const char* command :
       {"run", "specimen", "sweep", "calibrate", "diff", "material-point", "bench", "check",
        "schema"}) {
    EXPECT_NE(r.out.find(std::string("  ") + command + " "), std::string::npos) << command;
    const CliResult help = run_rockfrac({command, "--help"});
    EXPECT_EQ(help.code, exit_ok) << command;
    EXPECT_EQ(help.out.rfind(std::string("usage: rockfrac ") + command, 0), 0u) << help.out;
    EXPECT_EQ(run_rockfrac({"help", command}).out, help.out) << command;
  }
  EXPECT_NE(run_rockfrac({"run", "-h"}).out.find("--dump-config"), std::string::npos);
}

TEST(Cli, UsageErrorsExitWithTwo) {
  CliResult r = run_rockfrac({});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("usage: rockfrac COMMAND"), std::string::npos);
  r = run_rockfrac({"chek", "x.toml"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("unknown command 'chek'; did you mean 'check'?"), std::string::npos)
      << r.err;
  const std::string scenario = (test::source_dir() / "scenarios" / "brazilian.toml").string();
  r = run_rockfrac({"run", scenario, "--wacth"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("unknown option '--wacth'; did you mean '--watch'?"), std::string::npos);
  r = run_rockfrac({"run"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("expected one SCENARIO, got 0"), std::string::npos) << r.err;
  r = run_rockfrac({"run", scenario, "--out"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("--out needs a value"), std::string::npos) << r.err;
  r = run_rockfrac({"run", scenario, "--resume", "/nonexistent/run"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("--resume /nonexistent/run: no such run folder"), std::string::npos);
  r = run_rockfrac({"run", scenario, "--watch=yes"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("--watch takes no value"), std::string::npos);
  const std::string sweep =
      (test::source_dir() / "scenarios" / "sweeps" / "ucs_fast_rates.toml").string();
  r = run_rockfrac({"sweep", sweep, "--jobs", "0"});
  EXPECT_EQ(r.code, exit_usage);
  EXPECT_NE(r.err.find("--jobs 0: expected a positive integer"), std::string::npos) << r.err;
  r = run_rockfrac({"bench", scenario, "--steps=ten"});
  EXPECT_EQ(r.code, exit_usage);
}

// Until the lead wires the loop, run/specimen/sweep/bench validate everything and then say
// so with exit code 3.
TEST(Cli, CommandsWithoutTheirHookReportNotAvailable) {
  const std::string scenario = (test::source_dir() / "scenarios" / "brazilian.toml").string();
  const std::string sweep =
      (test::source_dir() / "scenarios" / "sweeps" / "brazilian_rates.toml").string();
  const std::string targets =
      (test::source_dir() / "scenarios" / "targets" / "lac_du_bonnet.toml").string();
  for (const std::vector<std::string>& args : {std::vector<std::string>{"run", scenario},
                                               {"specimen", scenario},
                                               {"sweep", sweep},
                                               {"calibrate", targets},
                                               {"bench", scenario},
                                               {"diff", "a.png", "b.png"},
                                               {"material-point", "--rate", "1"}}) {
    const CliResult r = run_rockfrac(args);
    EXPECT_EQ(r.code, exit_not_available) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("not wired into this build yet"), std::string::npos) << r.err;
  }
  const CliResult run = run_rockfrac({"run", scenario});
  EXPECT_NE(run.err.find("scenario 'brazilian' (" + scenario +
                         ") is valid, output would go to "
                         "runs/brazilian, but the game loop is missing"),
            std::string::npos)
      << run.err;
}

TEST(Cli, RunHandsTheValidatedRequestToTheLoop) {
  ScratchDir dir;
  const std::string scenario =
      (test::source_dir() / "scenarios" / "fast" / "ucs_fast.toml").string();
  RunRequest seen;
  CommandHooks hooks;
  hooks.run = [&](const RunRequest& r) {
    seen = r;
    return 0;
  };
  const fs::path out = dir.path() / "out";
  const CliResult r = run_rockfrac({"run", scenario, "--out", out.string(), "--watch",
                                    "--no-render", "--set", "solver.av_alpha=0.5"},
                                   hooks);
  EXPECT_EQ(r.code, exit_ok) << r.err;
  EXPECT_EQ(seen.scenario_file, scenario);
  EXPECT_EQ(seen.out_dir, out);
  EXPECT_TRUE(seen.watch);
  EXPECT_FALSE(seen.render);
  EXPECT_FALSE(seen.resume_dir.has_value());
  ASSERT_EQ(seen.overrides.size(), 1u);
  EXPECT_EQ(seen.overrides[0].key, "solver.av_alpha");
  EXPECT_EQ(seen.scenario.config.simulation.solver.av_alpha, 0.5);
  // ucs_fast, compression_block, granite, lac_du_bonnet, discretisation, paper/granite,
  // paper/discretisation
  EXPECT_EQ(seen.scenario.files.size(), 7u);

  fs::create_directories(dir.path() / "old_run");
  run_rockfrac({"run", scenario, "--resume", (dir.path() / "old_run").string()}, hooks);
  EXPECT_EQ(seen.resume_dir, dir.path() / "old_run");
  EXPECT_EQ(seen.out_dir, dir.path() / "old_run");
  const CliResult both = run_rockfrac(
      {"run", scenario, "--resume", (dir.path() / "old_run").string(), "--out", "x"}, hooks);
  EXPECT_EQ(both.code, exit_usage);
}

TEST(Cli, DumpConfigLoadsBackToTheSameConfiguration) {
  ScratchDir dir;
  const fs::path scenario = test::source_dir() / "scenarios" / "brazilian_50.toml";
  const CliResult r = run_rockfrac(
      {"run", scenario.string(), "--dump-config", "--set", "minerals.quartz.weibull_m=7"});
  EXPECT_EQ(r.code, exit_ok) << r.err;
  EXPECT_EQ(r.out.rfind("# rockfrac 0.1.0", 0), 0u);
  EXPECT_NE(r.out.find("\n# --set minerals.quartz.weibull_m=7\n"), std::string::npos);
  EXPECT_NE(r.out.find("\nstrain_rate = \"50 /s\"  # live [DEFAULT]\n"), std::string::npos);
  const LoadedScenario reloaded = load_scenario(dir.write("dump.toml", r.out));
  const LoadedScenario direct =
      load_scenario(scenario, {parse_override("minerals.quartz.weibull_m=7")});
  EXPECT_TRUE(reloaded.config == direct.config);
  EXPECT_EQ(reloaded.config.simulation.minerals[1].weibull_m, 7.0);
}

TEST(Cli, SweepListsRunsAndPassesThePlan) {
  const std::string sweep =
      (test::source_dir() / "scenarios" / "sweeps" / "brazilian_fast_rates.toml").string();
  CliResult r = run_rockfrac({"sweep", sweep, "--list"});
  EXPECT_EQ(r.code, exit_ok) << r.err;
  EXPECT_NE(r.out.find("  brazilian_fast_50: loading.strain_rate = 50 /s;\n"), std::string::npos);
  SweepRequest seen;
  CommandHooks hooks;
  hooks.sweep = [&](const SweepRequest& s) {
    seen = s;
    return 0;
  };
  r = run_rockfrac({"sweep", sweep, "--jobs", "2", "--out", "sweep_out"}, hooks);
  EXPECT_EQ(r.code, exit_ok) << r.err;
  EXPECT_EQ(seen.jobs, 2);
  EXPECT_EQ(seen.out_dir, "sweep_out");
  EXPECT_EQ(seen.plan.runs.size(), 5u);
}

TEST(Cli, BenchAndSpecimenPassTheirRequests) {
  const std::string scenario =
      (test::source_dir() / "scenarios" / "fast" / "rectangle_fast.toml").string();
  BenchRequest bench;
  SpecimenRequest specimen;
  CommandHooks hooks;
  hooks.bench = [&](const BenchRequest& b) {
    bench = b;
    return 0;
  };
  hooks.specimen = [&](const SpecimenRequest& s) {
    specimen = s;
    return 1;  // the hook's exit code is the command's
  };
  EXPECT_EQ(run_rockfrac({"bench", scenario, "--steps", "50"}, hooks).code, exit_ok);
  EXPECT_EQ(bench.steps, 50);
  EXPECT_EQ(run_rockfrac({"bench", scenario}, hooks).code, exit_ok);
  EXPECT_EQ(bench.steps, 200);  // the default
  EXPECT_EQ(run_rockfrac({"specimen", scenario}, hooks).code, exit_run_failed);
  EXPECT_EQ(specimen.out_dir, fs::path("runs") / "rectangle_fast");
}

// The one parser of every command (app/cli/options.h): values, flags, repeats, numbers.
TEST(Options, OneParserForEveryCommand) {
  const std::vector<OptionSpec> specs = {{"--out", "DIR", ""}, {"--watch", "", ""},
                                         {"--set", "KEY=VALUE", ""}, {"--tolerance", "N", ""}};
  const ParsedArgs args = parse_options(specs, {"a.toml", "--out=x", "--set", "a=1", "--set", "b=2",
                                                "--watch", "--tolerance", "300"});
  EXPECT_EQ(args.positionals, std::vector<std::string>{"a.toml"});
  EXPECT_EQ(args.value("--out"), "x");
  EXPECT_EQ(args.values("--set"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_TRUE(args.has("--watch"));
  auto message = [&](auto f) {
    try {
      f();
    } catch (const UsageError& e) {
      return e.message;
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { real_option(args, "--tolerance", 0, std::pair(0.0, 255.0)); }),
            "--tolerance 300: expected a number from 0 to 255");
  EXPECT_EQ(real_option(args, "--tolerance", 0), 300.0);
  auto count = [&](const std::string& text) {
    return [&specs, text] {
      positive_integer_option(parse_options(specs, {"--out", text}), "--out", 1);
    };
  };
  EXPECT_EQ(message(count("zero")), "--out zero: expected a number");
  EXPECT_EQ(message(count("2.5")), "--out 2.5: expected a positive integer");
  EXPECT_EQ(message(count("0")), "--out 0: expected a positive integer");
  EXPECT_EQ(message([&] { parse_options(specs, {"--out"}); }), "--out needs a value: --out DIR");
  EXPECT_EQ(message([&] { parse_options(specs, {"--watch=1"}); }), "--watch takes no value");
  EXPECT_EQ(message([&] { parse_options(specs, {"--wacth"}, nearest_name); }),
            "unknown option '--wacth'; did you mean '--watch'?");
}

TEST(Cli, DiffAndMaterialPointHooksGetTheirArguments) {
  std::vector<std::string> seen;
  CommandHooks hooks;
  hooks.diff = [&](int argc, char** argv) {
    seen.assign(argv, argv + argc);
    return 4;
  };
  hooks.material_point = hooks.diff;
  EXPECT_EQ(run_rockfrac({"diff", "a.png", "b.png", "--tolerance", "2"}, hooks).code, 4);
  EXPECT_EQ(seen, (std::vector<std::string>{"diff", "a.png", "b.png", "--tolerance", "2"}));
  EXPECT_EQ(run_rockfrac({"material-point", "--help"}, hooks).code, 4);
  EXPECT_EQ(seen, (std::vector<std::string>{"material-point", "--help"}));
}

TEST(Cli, SchemaMarkdownIsTheDocsText) {
  const CliResult r = run_rockfrac({"schema", "--markdown"});
  EXPECT_EQ(r.code, exit_ok);
  EXPECT_EQ(r.out, schema_markdown());
  const CliResult plain = run_rockfrac({"schema"});
  EXPECT_NE(
      plain.out.find("solver.av_alpha = 1  (live, [DEFAULT; L:S5]) a number, 0 <= value <= 10\n"),
      std::string::npos)
      << plain.out.substr(0, 2000);
}

// The real executable, as a child process: exit codes reach the shell.
TEST(CliExecutable, ExitCodesReachTheShell) {
  ScratchDir dir;
  const fs::path bad = dir.write("bad.toml", "schema_version = 1\n[solver]\ncourant = 9\n");
  const fs::path err = dir.path() / "err.txt";
  auto status = [](const std::string& command) {
    const int s = std::system(command.c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  const std::string exe = ROCKFRAC_EXECUTABLE;
  EXPECT_EQ(status(exe + " --version > /dev/null"), 0);
  EXPECT_EQ(status(exe + " check " + bad.string() + " 2> " + err.string()), 2);
  std::ifstream in(err);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, bad.string() +
                      ":3:11: error: solver.courant = 9: out of range; allowed 0 < value <= 1");
  // an output folder that cannot be created: the run fails (1) before it starts
  const fs::path blocker = dir.write("not_a_folder", "x");
  EXPECT_EQ(status(exe + " run " + (test::source_dir() / "scenarios/fast/ucs_fast.toml").string() +
                   " --out " + (blocker / "run").string() + " 2> /dev/null"),
            1);
}

}  // namespace
}  // namespace rockfrac::app
