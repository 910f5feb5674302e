// The work behind the subcommands of app/cli/cli.h, wired into CommandHooks by main.cpp:
//   run             app/run/run_loop.h (the game loop)
//   specimen        grains, particles, mineral fractions (Table 2) and mineral maps (Fig. 4)
//   sweep           app/study/sweep_runner.h
//   calibrate       app/study/calibration.h
//   bench           solver throughput and the per-stage profile
//   material-point  engine/materials/material_point.h on the command line
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string_view>

#include "app/cli/cli.h"

namespace rockfrac::app {

// `rockfrac run`: blocks SIGINT/SIGTERM for the loop, watches the scenario files with
// --watch, redraws the progress line when stderr is a terminal.
int run_command(const RunRequest& request, std::ostream& out, std::ostream& err);

// The line for a SIGINT/SIGTERM that came after `command` (run, sweep, ...) had ended complete,
// its files complete: run_command's after its loop, main.cpp's for one still pending at exit.
void report_interrupt_after_end(std::ostream& err, std::string_view command);

// `rockfrac specimen SCENARIO [--out DIR]`: in DIR, grains.csv and particles.csv (the
// scenario's sample), mineral_fractions.md (targets, N1, disc and block: the paper's Table
// 2, and how the polycrystal was made), minerals_n1.png and minerals_<sample>.png (the
// paper's Figure 4).
int specimen_command(const SpecimenRequest& request, std::ostream& out, std::ostream& err);

// `rockfrac bench SCENARIO --steps N`: builds the model, times N steps after one warm-up
// step, prints particle-steps per second and the stage profile (Scratch::stage_seconds).
int bench_command(const BenchRequest& request, std::ostream& out, std::ostream& err);

// `rockfrac material-point [options]` (argv[0] is "material-point"); --help lists the options.
int material_point_command(int argc, char** argv, std::ostream& out, std::ostream& err);

// Every hook of CommandHooks, printing to out and err. `executable` is what sweeps start for
// their runs (the rockfrac binary).
CommandHooks standard_hooks(std::ostream& out, std::ostream& err,
                            const std::filesystem::path& executable);

}  // namespace rockfrac::app
