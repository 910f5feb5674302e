// Target files of `rockfrac calibrate` (app/study/calibration.h, docs/usage.md "calibrate"):
// macroscopic targets of a rock, the two tests that measure them, and the parameters that
// are fitted to them with their bounds.
//
//   schema_version = 1
//   [calibration]
//   name = "lac_du_bonnet"                       # default: the file name without .toml
//   ucs = "../tensile/ucs_1_tensile.toml"        # required: the compression test (UCS, E)
//   brazilian = "../tensile/brazilian_1_tensile.toml"   # required: the disc (BTS)
//   max_iterations = 6                           # 1..100
//   damping = 0.8                                # share of the secant step taken, (0, 1]
//   max_step = 2.0                               # largest factor of one step, (1, 100]
//   [set]                                        # scenario keys for both tests
//   lattice.spacing = "1 mm"
//   [targets.ucs]                                # ucs, brazilian, youngs_modulus
//   value = "200 MPa"
//   tolerance = "30 MPa"                         # or relative_tolerance = 0.1
//   source = "Martin and Chandler 1994"
//   [targets.poisson_ratio]                      # reported beside the fit, not fitted
//   value = 0.31
//   [targets.ucs_over_brazilian]                 # a lower bound of UCS / BTS, no lever
//   min = 15
//   [parameters.compressive_strength_scale]      # the levers, see CalibrationLever
//   target = "ucs"
//   start = 1.0
//   min = 0.5
//   max = 10
//   exponent = 0.7                               # first guess of d ln(target) / d ln(lever)
//
// Paths are relative to the file. Errors are ConfigErrors naming the file, line, key and the
// allowed values, like those of the scenario and sweep loaders.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/config/scenario.h"

namespace rockfrac::app {

// What a lever sets: a common factor over the three minerals' value of one key (so the order
// quartz > feldspar > biotite and the 6:3:1 mix hold by construction), or the value of
// solver.crack.shear_tension_factor itself.
enum class LeverKind {
  youngs_modulus_scale,
  compressive_strength_scale,
  tensile_strength_scale,
  fracture_energy_scale,
  shear_tension_factor,
};
// "youngs_modulus_scale", ...; the mineral key it scales ("youngs_modulus", ...; "" for the factor).
std::string lever_name(LeverKind kind);
std::string lever_mineral_key(LeverKind kind);
const std::vector<LeverKind>& all_levers();

// The measured quantities a target may name.
enum class TargetKind { ucs, brazilian, youngs_modulus };
std::string target_name(TargetKind kind);  // "ucs", "brazilian", "youngs_modulus"
inline constexpr int target_count = 3;

struct CalibrationTarget {
  TargetKind kind = TargetKind::ucs;
  double value = 0.0;      // [Pa]
  double tolerance = 0.0;  // absolute [Pa]: within when |measured - value| <= tolerance
  std::string source;      // provenance
};

struct CalibrationLever {
  LeverKind kind = LeverKind::youngs_modulus_scale;
  TargetKind target = TargetKind::ucs;  // what it is meant to move
  double start = 1.0, min = 1.0, max = 1.0;  // its value: a factor, or the shear_tension_factor
  double exponent = 1.0;  // first guess of d ln(target) / d ln(lever), before any secant
};

struct CalibrationPlan {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path ucs_scenario, brazilian_scenario;  // resolved relative to `file`
  std::vector<Override> set;  // [set], applied to both tests (checked against the schema)
  std::vector<CalibrationTarget> targets;  // fitted, in TargetKind order; at least one
  double poisson_ratio = NAN;              // reported only (NaN: none given)
  std::string poisson_source;
  double min_ucs_over_brazilian = NAN;  // NaN: none
  std::string ratio_source;
  std::vector<CalibrationLever> levers;  // in file order: a target's first lever goes first
  int max_iterations = 6;
  double damping = 0.8;
  double max_step = 2.0;
};

// Whether a TOML file is a calibration target file (has a [calibration] table). False for
// unreadable or invalid files, like is_sweep_file.
bool is_calibration_file(const std::filesystem::path& file);

// Load and validate a target file; the two scenarios are loaded with [set] applied to check
// them. Throws ConfigError.
CalibrationPlan load_calibration(const std::filesystem::path& file);

// What `rockfrac check TARGETS` prints: the two scenarios, [set], each target with its
// tolerance and source, and each lever with its start and bounds.
std::string calibration_summary(const CalibrationPlan& plan);

}  // namespace rockfrac::app
