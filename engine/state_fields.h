// The per-particle fields of State, written once (docs/engine.md §1, "Model / State / Scratch").
//
// X(name, unit, description). Allocation, reset, hashing, checkpoints and VTK export are all
// generated from this table, so a new field cannot be forgotten by any of them. The fields
// frames can be coloured by are a list of their own (app/config/render_fields.h): some are
// derived (mean pressure, speed), mineral comes from the Model, and the leap-frog rates are
// not drawn.
//
// Time levels of the leap-frog scheme (docs/engine.md §3.10): positions live at full steps t_n,
// the state Q = {v, rho, sigma, e} at half steps t_{n-1/2}; the rates R^{n-1} are those of
// the previous step, needed to predict Q to t_n.
#pragma once

#define ROCKFRAC_STATE_FIELDS(X)                                                      \
  X(x, "m", "position x (full step)")                                                 \
  X(y, "m", "position y (full step)")                                                 \
  X(vx, "m/s", "velocity x (half step)")                                              \
  X(vy, "m/s", "velocity y (half step)")                                              \
  X(rho, "kg/m^3", "mass density (half step)")                                        \
  X(sxx, "Pa", "Cauchy stress xx, tension positive (half step)")                      \
  X(syy, "Pa", "Cauchy stress yy, tension positive (half step)")                      \
  X(sxy, "Pa", "Cauchy stress xy (half step)")                                        \
  X(e, "J/kg", "specific internal energy (half step)")                                \
  X(damage, "-", "scalar damage D in [0, 1]")                                         \
  X(plastic_strain, "-", "accumulated equivalent plastic strain")                     \
  X(dissipation, "J/kg", "plastic work per unit mass, sum of sigma : d eps_p / rho")    \
  X(rate_vx, "m/s^2", "leap-frog rate R^{n-1}: dvx/dt")                               \
  X(rate_vy, "m/s^2", "leap-frog rate R^{n-1}: dvy/dt")                               \
  X(rate_rho, "kg/m^3/s", "leap-frog rate R^{n-1}: drho/dt")                          \
  X(rate_sxx, "Pa/s", "leap-frog rate R^{n-1}: dsxx/dt")                              \
  X(rate_syy, "Pa/s", "leap-frog rate R^{n-1}: dsyy/dt")                              \
  X(rate_sxy, "Pa/s", "leap-frog rate R^{n-1}: dsxy/dt")                              \
  X(rate_e, "J/kg/s", "leap-frog rate R^{n-1}: de/dt")                                \
  ROCKFRAC_TENSILE_CHANNEL_FIELDS(X)

// The fields of the tensile (mode I) crack channel of "utss_tensile_damage" (docs/materials.md
// §7). Every other material leaves them 0, and a field that is 0 at every particle does not
// enter state_hash (state.h), so the hashes of the older models are those they had before the
// channel existed.
#define ROCKFRAC_TENSILE_CHANNEL_FIELDS(X)                                                  \
  X(shear_damage, "-", "UTSS (shear/crushing) damage D_s of utss_tensile_damage")           \
  X(tensile_damage, "-", "tensile (mode I) damage d_t = kappa / eps_u, crack-band softening") \
  X(crack_normal_x, "-", "crack normal n_x (0, 0 = no crack)")                             \
  X(crack_normal_y, "-", "crack normal n_y")
