// A specimen: SPH particle centres on the N1 lattice, cut to a sample shape, each with a
// mineral, a grain and Weibull strength/modulus scales (physics.md section 2).
//
// This is plain data handed from the specimen generator to Model construction; it knows
// nothing of the solver.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/config.h"

namespace rockfrac {

using Point2 = std::array<double, 2>;  // (x, y) [m]

// One Voronoi grain clipped to the N1 rectangle.
struct Grain {
  Point2 seed{};                 // generating point [m]
  std::vector<Point2> polygon;   // convex cell, counter-clockwise [m]
  double area = 0.0;             // polygon area [m^2]
  int mineral = 0;               // index into SimulationConfig::minerals
};

// The microstructure of N1: seeds, grains, and how they were generated.
struct Polycrystal {
  std::uint64_t rng_seed = 0;          // seed of the generator
  std::string rng_name = "std::mt19937_64";
  std::vector<Grain> grains;
  int classification_draws = 0;        // how many mineral draws were needed (section 2.5)
};

struct Specimen {
  std::string shape;                   // "n1", "disc", "block", "rectangle"
  double spacing = 0.0;                // lattice spacing dx [m]
  std::vector<double> x, y;            // particle centres [m]
  std::vector<int> lattice_index;      // index of the particle in the N1 lattice (row-major)
  std::vector<int> mineral;            // mineral index per particle
  std::vector<int> grain;              // grain id per particle, -1 without polycrystal
  std::vector<double> strength_scale;  // Weibull w per particle (sigma_c, sigma_t scale) [-]
  std::vector<double> modulus_scale;   // E scale per particle [-] (1 unless scattered)
  std::shared_ptr<const Polycrystal> polycrystal;  // null for homogeneous specimens

  std::size_t size() const { return x.size(); }
};

// Build the N1 lattice (with its polycrystal when config.polycrystal.enabled) and cut the
// sample of config.sample from its centre. Cut samples inherit N1's minerals and Weibull
// samples particle by particle (physics.md 2.2).
Specimen build_specimen(const SimulationConfig& config);

// Keep only the particles whose indices are listed (in that order).
Specimen select_particles(const Specimen& parent, const std::vector<int>& keep,
                          const std::string& shape);

// Fraction of particles of each mineral (the paper's Table 2 per sample) [-].
std::vector<double> mineral_fractions(const Specimen& specimen, int mineral_count);

}  // namespace rockfrac
