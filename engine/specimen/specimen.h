// A specimen: SPH particle centres on the N1 lattice, cut to a sample shape, each with a
// mineral, a grain and Weibull strength/modulus scales (docs/specimen.md §1-§7).
//
// This is plain data handed from the specimen generator to Model construction; it knows
// nothing of the solver. The generator, stage by stage (docs/specimen.md):
//   1. seed points by random sequential addition, Eq. (6)        seeds.h       (2.4)
//   2. their Voronoi cells clipped to the N1 rectangle, Eq. (5)  voronoi.h     (2.3)
//   3. lattice particles -> grains by the crossing test          assignment.h  (2.6)
//   4. grains -> minerals, redrawn until the 6:3:1 targets hold   minerals.h    (2.5)
//   5. per-particle Weibull strength (and modulus) scales         weibull.h     (2.8)
//   6. samples cut from N1 inherit all of it particle by particle lattice.h     (2.2)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/config.h"
#include "engine/specimen/polygon.h"
#include "engine/work_monitor.h"

namespace rockfrac {

// One Voronoi grain clipped to the N1 rectangle.
struct Grain {
  Point2 seed{};                 // generating point [m]
  std::vector<Point2> polygon;   // convex cell, counter-clockwise [m]
  double area = 0.0;             // polygon area [m^2]
  int mineral = 0;               // index into SimulationConfig::minerals
  int particle_count = 0;        // N1 particles assigned to this grain
};

// The microstructure of N1: seeds, grains, and how they were generated.
struct Polycrystal {
  std::uint64_t rng_seed = 0;          // seed of the generator (PolycrystalConfig::seed)
  std::string rng_name = "std::mt19937_64";
  std::string rng_streams;             // how the per-stage streams derive from rng_seed
  std::vector<Grain> grains;           // in seed acceptance order
  std::int64_t seed_trials = 0;        // RSA trial points drawn (section 2.4)
  int classification_draws = 0;        // how many mineral draws were needed (section 2.5)
  FractionMeasure fraction_measure = FractionMeasure::particle_count;  // what the draws met
  int particles_without_polygon = 0;   // crossing test found no cell: nearest seed (2.6)
  int particles_in_several_polygons = 0;  // crossing test found several: nearest seed
  int nearest_seed_disagreements = 0;  // crossing-test grain != nearest seed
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
  std::vector<double> area;            // particle area [m^2] (mass rho area) where it is not
                                       // dx^2: blue noise (arrangement.h); empty = dx^2 each
  std::shared_ptr<const Polycrystal> polycrystal;  // null for homogeneous specimens

  std::size_t size() const { return x.size(); }
};

// The parent specimen N1: its lattice, with the polycrystal when config.polycrystal.enabled,
// otherwise the homogeneous mineral without scatter. Throws std::invalid_argument naming the
// parameter for bad parameters, std::runtime_error if the mineral fractions cannot be met.
// `monitor` reaches the seed generation (seeds.h), the one stage that can take long.
Specimen build_n1_specimen(const SimulationConfig& config, const WorkMonitor& monitor = {});

// The sample of `sample` cut from n1 (built from `lattice`), inheriting its particles' data,
// with its weak particle (weaken_nearest_particle) and notch (cut_notch); flat_angle_degrees > 0
// cuts the flats of the flattened disc (lattice.h cut_sample; disc_flat_angle_degrees).
Specimen cut_specimen(const Specimen& n1, const LatticeConfig& lattice, const SampleConfig& sample,
                      double flat_angle_degrees = 0.0);

// The loading angle 2 alpha of the flats the configuration cuts into its disc [degrees]: the
// loading's flat_loading_angle_degrees for a Brazilian disc with the flattened contact, else 0.
double disc_flat_angle_degrees(const SimulationConfig& config);

// The particle nearest sample.weak_particle_position (the first of equals) has its strength
// scale multiplied by sample.weak_particle_strength_factor (nothing when it is 1): the weak
// spot where the tension plate's crack starts.
void weaken_nearest_particle(Specimen& specimen, const SampleConfig& sample);

// specimen without the particles of sample's edge notch (notch_length from the left edge, at
// the height weak_particle_position[1], one dx high); specimen itself when notch_length = 0.
Specimen cut_notch(const Specimen& specimen, const SampleConfig& sample);

// Build N1 and cut the sample of config.sample from its centre. Cut samples inherit N1's
// minerals and Weibull samples particle by particle (docs/specimen.md §7).
Specimen build_specimen(const SimulationConfig& config, const WorkMonitor& monitor = {});

// Keep only the particles whose indices are listed (in that order).
Specimen select_particles(const Specimen& parent, const std::vector<int>& keep,
                          const std::string& shape);

// Fraction of particles of each mineral (the paper's Table 2 per sample) [-].
std::vector<double> mineral_fractions(const Specimen& specimen, int mineral_count);

// Fraction of the N1 rectangle covered by the clipped cells of each mineral [-].
std::vector<double> mineral_area_fractions(const Polycrystal& polycrystal, int mineral_count);

// Every check build_n1_specimen makes on the polycrystal parameters, without building.
void validate_polycrystal(const PolycrystalConfig& config,
                          const std::vector<MineralProperties>& minerals);

// FNV-1a hash of every particle array, the shape, the spacing and the polycrystal (seed,
// grains, polygons, minerals): equal specimens have equal hashes.
std::uint64_t specimen_hash(const Specimen& specimen);

const char* shape_name(SampleShape shape);

}  // namespace rockfrac
