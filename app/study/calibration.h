// `rockfrac calibrate TARGETS [--out DIR] [--jobs N]`: fit the minerals' strengths, stiffness
// and G_f (common factors over the three minerals) and the shear channel's tension factor to
// the macroscopic targets of a target file (app/config/calibration_targets.h), iteration by
// iteration (docs/materials.md §7.9, docs/usage.md "calibrate").
//
// Iteration k runs the file's compression test and Brazilian disc with the levers of that
// iteration as a two-run sweep (app/study/sweep_runner.h: child `rockfrac run` processes, up
// to --jobs side by side) in DIR/iteration_KK/{ucs,brazilian}/, reads their summary.json (UCS
// = strength_Pa of the block, E = its loading_modulus_Pa, BTS = strength_Pa of the disc),
// then writes DIR/iterations.csv and DIR/report.md with every iteration so far and
// DIR/granite.toml (the best iteration's minerals as an include file), and takes the next
// levers from app/study/calibration_fit.h. It stops when every target is met (exit 0), at
// max_iterations or when a target's levers are saturated (exit 1, the report says which, with
// numbers), or on Ctrl-C (the running runs checkpoint, exit 130).
//
// Running it again resumes: the update rule depends only on the iterations before, so every
// iteration gets the same levers again, and the sweep skips the runs that are complete for the
// same configuration (and resumes those that left a checkpoint).
#pragma once

#include "app/cli/requests.h"
#include "app/study/sweep_runner.h"

namespace rockfrac::app {

int run_calibration(const CalibrateRequest& request, const SweepEnvironment& env);

}  // namespace rockfrac::app
