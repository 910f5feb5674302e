// Model: everything fixed while the solver steps (the MuJoCo mjModel of rockfrac).
//
// Built once from a SimulationConfig and a Specimen. Particles are reordered by cell of the
// neighbour grid for memory locality; `specimen_index` maps engine order back to the
// specimen. Between steps the app may change the live numerical parameters (`solver`
// viscosity and smoothing coefficients, `platens.speed`); everything else is fixed.
#pragma once

#include <memory>
#include <vector>

#include "engine/config.h"
#include "engine/kernel.h"
#include "engine/material.h"
#include "engine/specimen/specimen.h"

namespace rockfrac {

// The rigid platens and their velocity law (docs/engine.md §5.1-§5.2, §5.4).
struct Platens {
  bool enabled = false;
  double start_y[2] = {0, 0};    // planes at t = 0: [0] top, [1] bottom [m]
  double direction[2] = {-1, 1}; // unit normal motion: top moves down, bottom up (tension: out)
  bool moving[2] = {true, true};
  double speed = 0.0;            // v0 of each moving platen after the ramp [m/s] (live)
  double ramp_time = 0.0;        // t0 [s]
  bool sticking = false;         // false: free slip (tangential velocity mirrored as is)
  // Flat planes that continue the hexagonal lattice (loading.platen_ghosts = lattice, docs/
  // engine.md §5.4), per real particle in engine order: the ghost of i mirrors the midpoint of
  // i and ghost_partner[i], its neighbour a along its row. At a row's end (ghost_partner -1)
  // the kinematics are extrapolated from i and ghost_back[i], its neighbour on the other side;
  // a particle alone in its row (both -1) is moved by ghost_glide[i] = +-a/2 [m] along the
  // plane. All empty: the plain mirror.
  std::vector<int> ghost_partner;
  std::vector<int> ghost_back;
  std::vector<double> ghost_glide;
  // Curved jaws (docs/engine.md §5.9): platen w is then the circle of radius jaw_radius about
  // (jaw_centre_x, jaw_centre_y(w)), its apex (the point on the vertical through the centre)
  // at State::platen_y[w]. The top jaw is the part of its circle above the centre, the bottom
  // jaw the part below. false: flat planes y = platen_y[w].
  bool curved = false;
  double jaw_radius = 0.0;       // R_j [m]
  double jaw_centre_x = 0.0;     // x of both jaw centres [m]
  double jaw_contact_gap = 0.05; // g: ghosts fade out over a gap of g dx (jaws.h) [-]

  // y of the centre of jaw w's circle when its apex is at apex_y [m]: below the apex for the
  // top jaw, above it for the bottom one.
  double jaw_centre_y(int w, double apex_y) const {
    return w == 0 ? apex_y - jaw_radius : apex_y + jaw_radius;
  }

  // Speed of a moving platen at time t: v0 t/t0 for t < t0, then v0 [m/s] (Eq. 7, DEFAULT
  // linear ramp).
  double speed_at(double t) const {
    return (ramp_time > 0.0 && t < ramp_time) ? speed * t / ramp_time : speed;
  }
  // Velocity (y component) of platen w at time t [m/s].
  double velocity(int w, double t) const { return moving[w] ? direction[w] * speed_at(t) : 0.0; }
};

// Axis-aligned extent of a particle set [m].
struct Extent {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

// The per-particle constants of Model, written once: X(type, name, unit, description). Their
// declaration and their sizing in build_model() are generated from this table, so a new
// array cannot be left unsized. Size n, engine order.
#define ROCKFRAC_MODEL_PARTICLE_FIELDS(X)                                                 \
  X(double, x0, "m", "reference position x")                                              \
  X(double, y0, "m", "reference position y")                                              \
  X(double, mass, "kg/m", "m_i = rho_i dx^2 (blue noise: rho_i A_i), per unit thickness") \
  X(double, density0, "kg/m^3", "reference density rho_i")                                \
  X(double, youngs_modulus, "Pa", "E_i")                                                  \
  X(double, poisson_ratio, "-", "nu_i")                                                   \
  X(double, sound_speed, "m/s", "c_i = sqrt((K + 4G/3)/rho) (docs/engine.md §3.9)")       \
  X(double, stiffness_11, "Pa", "E/(1-nu^2), plane stress")                               \
  X(double, stiffness_12, "Pa", "nu E/(1-nu^2)")                                          \
  X(double, stiffness_shear, "Pa", "E/(1+nu) = 2G")                                       \
  X(int, mineral, "-", "mineral index")                                                   \
  X(int, grain, "-", "grain id (-1 without polycrystal)")                                 \
  X(double, strength_scale, "-", "Weibull w")                                             \
  X(int, specimen_index, "-", "index of the particle in the Specimen")

struct Model {
  // --- discretisation
  int particle_count = 0;        // n real particles
  double spacing = 0.0;          // lattice spacing dx [m]
  double smoothing_length = 0.0; // h [m]
  CubicSplineKernel kernel;
  double dt = 0.0;               // fixed leap-frog step [s]

  // --- per-particle static data (size n, engine order): ROCKFRAC_MODEL_PARTICLE_FIELDS
#define ROCKFRAC_DECLARE_MODEL_FIELD(type, name, unit, doc) std::vector<type> name;  // [unit] doc
  ROCKFRAC_MODEL_PARTICLE_FIELDS(ROCKFRAC_DECLARE_MODEL_FIELD)
#undef ROCKFRAC_DECLARE_MODEL_FIELD

  // --- materials
  std::vector<MineralProperties> minerals;
  std::shared_ptr<const Material> material;

  // --- numerics and loading
  SolverConfig solver;          // av_alpha, av_beta, smoothing are live
  Platens platens;
  LoadingTest test = LoadingTest::none;
  Extent sample_extent;         // of the reference configuration [m]
  double nominal_length = 0.0;  // L along the loading direction [m]
  double loaded_width = 0.0;    // UCS: width W; Brazilian: diameter D [m]
  double max_sound_speed = 0.0; // max_i c_i [m/s]
  // Brazilian strength sigma_t = strength_factor 2 P / (pi D): 1 for the round disc [L: ISRM],
  // k(alpha) of Wang et al. (2004) for the flattened disc (docs/engine.md §5.9).
  double strength_factor = 1.0;

  // Specimen the model was built from (positions in specimen order, polycrystal).
  std::shared_ptr<const Specimen> specimen;
};

// Build the Model of a configuration from its specimen. Throws std::invalid_argument
// with a message naming the parameter when the configuration cannot be built.
Model build_model(const SimulationConfig& config, const Specimen& specimen);

// Platen speed v0 that gives config.loading.strain_rate on a sample of nominal length L:
// eps_dot = 2 v0 / L (both move) or v0 / L (one moves) (docs/engine.md §5.2).
double platen_speed_for_rate(const LoadingConfig& loading, double nominal_length);

}  // namespace rockfrac
