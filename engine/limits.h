// Limits of the parameters the engine accepts: one table for the engine's own checks
// (build_model, the specimen generator, the materials) and for the scenario schema
// (app/config_schema.cpp) and its cross-key rules (app/config_constraints.cpp), so that every
// value `rockfrac check` accepts also builds a model (issue 13, acceptance point 5).
#pragma once

#include <cstdint>

namespace rockfrac::limits {

// h/dx [-]. Below 0.5 the kernel support 2h holds fewer than the 4 nearest lattice
// neighbours; above 3 the neighbour rows of 2 pi (2h/dx)^2 entries make a particle cost
// ~1.3 kB + 0.63 kB (h/dx)^2 (docs/usage.md, "Limits"), and the physics is over-smoothed.
inline constexpr double min_smoothing_length_ratio = 0.5;
inline constexpr double max_smoothing_length_ratio = 3.0;

// Courant number C of dt = C h / (c + |v|), 0 < C <= max_courant (docs/engine.md §3.9).
inline constexpr double max_courant = 1.0;

// Conservative smoothing alpha_cs, 0 <= alpha_cs <= max_smoothing: above 1/2 a particle
// would take more of its neighbours' average than it keeps of its own value (docs/engine.md §3.8).
inline constexpr double max_smoothing = 0.5;

// Weibull homogeneity index m >= min_weibull_m. w = x^(1/m) / Gamma(1 + 1/m) with
// x = -ln(1 - xi) >= 1.1e-16 (xi >= 2^-53) stays a normal double for 1/m <= 19 (x^19 >=
// 1e-304); below m ~ 0.05 it underflows to 0 and Gamma(1 + 2/m) of weibull_cv overflows.
// 0.1 leaves a factor 2 (docs/specimen.md §6; the paper's rocks have m of 1 to 50).
inline constexpr double min_weibull_m = 0.1;

// Seed points of the polycrystal (docs/specimen.md §2). Random sequential addition with spacing
// l_min jams at a covered fraction of 0.547 of discs of diameter l_min, about
// 0.697 A / l_min^2 points in a box of area A (estimated_seed_count, seeds.h): the default
// N1 (50 mm x 100 mm, l_min = 3 mm) has 384. max_seed_points allows l_min down to 0.19 mm
// there (the paper's text, 0.3 mm, gives 36425 seeds in 6 s). Each trial compares itself with
// the seeds of the 3 x 3 grid cells of side l_max around it, ~6.3 (l_max / l_min)^2 of them
// near saturation: max_seed_distance_checks bounds that work whatever the keys are (docs/
// usage.md, "Limits", has the measured rate), and the schema caps max_consecutive_rejections.
inline constexpr double max_seed_points = 1e5;
inline constexpr std::int64_t max_seed_distance_checks = 2'000'000'000;
inline constexpr int max_consecutive_rejections = 10'000'000;

// Poisson's ratio nu of a mineral, min_poisson_ratio < nu < max_poisson_ratio (open): the
// bulk modulus K = E / (3 (1 - 2 nu)) and the shear modulus G = E / (2 (1 + nu)) are then
// positive and finite, so the elastic energy is positive definite (sound speed of model.cpp).
inline constexpr double min_poisson_ratio = -1.0;
inline constexpr double max_poisson_ratio = 0.5;

// UTSS intermediate principal stress weight b, 0 <= b <= max_utss_b (Yu's twin shear
// criterion is defined on [0, 1]; docs/materials.md §1.2). The pressure exponent M_f of the
// fractured surface, 0 < M_f < max_fractured_M (open): M_f >= 1 would make the fractured
// strength grow at least linearly with pressure (docs/materials.md §1.3).
inline constexpr double max_utss_b = 1.0;
inline constexpr double max_fractured_M = 1.0;

// The Brazilian contacts (docs/engine.md §5.9). Curved jaws: R_j / R in [min, max]; the jaw's
// circle must hold the disc (ratio > 1), and beyond 10 R it is a flat platen in all but name.
// The flattened disc: 2 alpha in (0, max] degrees; at 60 degrees each flat is a radius wide.
inline constexpr double min_jaw_radius_ratio = 1.05;
inline constexpr double max_jaw_radius_ratio = 10.0;
inline constexpr double max_flat_loading_angle_degrees = 60.0;

// |sum of the target mineral fractions - 1| allowed (docs/specimen.md §5).
inline constexpr double fraction_sum_tolerance = 1e-9;

}  // namespace rockfrac::limits
