// The specimen generator of docs/specimen.md §1-§7: N1 lattice [P/D] (§1), RSA seeds (§2),
// Voronoi grains (§3), crossing-test assignment (§4), mineral classification (§5), Weibull
// scatter (§6), and the samples cut from N1 (§7). The stages are in their own files (specimen.h).
#include "engine/specimen/specimen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/hash.h"
#include "engine/specimen/assignment.h"
#include "engine/specimen/lattice.h"
#include "engine/specimen/minerals.h"
#include "engine/specimen/random.h"
#include "engine/specimen/seeds.h"
#include "engine/specimen/voronoi.h"
#include "engine/specimen/weibull.h"

namespace rockfrac {

namespace {

Specimen homogeneous_n1(const Lattice& lattice, int mineral) {
  Specimen s;
  s.shape = "n1";
  s.spacing = lattice.spacing;
  const int n = lattice.size();
  s.x.resize(n);
  s.y.resize(n);
  s.lattice_index.resize(n);
  for (int k = 0; k < n; ++k) {
    s.x[k] = lattice.x(k);
    s.y[k] = lattice.y(k);
    s.lattice_index[k] = k;
  }
  s.mineral.assign(n, mineral);
  s.grain.assign(n, -1);
  s.strength_scale.assign(n, 1.0);
  s.modulus_scale.assign(n, 1.0);
  s.area = lattice.areas;
  return s;
}

// The lattice of n1's own centres: the square lattice is rebuilt (its indices are row-major),
// the other arrangements take n1's points rather than generating them again.
Lattice lattice_of(const Specimen& n1, const LatticeConfig& config) {
  if (config.arrangement == Arrangement::square && config.rotation_degrees == 0.0)
    return n1_lattice(config);
  LatticeConfig frame = config;
  frame.arrangement = Arrangement::square;
  frame.rotation_degrees = 0.0;
  Lattice lattice = n1_lattice(frame);
  lattice.arrangement = config.arrangement;
  lattice.points.resize(n1.size());
  for (std::size_t k = 0; k < n1.size(); ++k) lattice.points[k] = {n1.x[k], n1.y[k]};
  return lattice;
}

void validate_homogeneous_mineral(const PolycrystalConfig& config, int mineral_count) {
  const int m = config.homogeneous_mineral;
  if (m < 0 || m >= mineral_count)
    throw std::invalid_argument("polycrystal.homogeneous_mineral = " + std::to_string(m) +
                                " is not a mineral index (0.." +
                                std::to_string(mineral_count - 1) + ")");
}

// Grains with their polygons, areas and N1 particle counts (minerals still unset).
std::vector<Grain> make_grains(const std::vector<Point2>& seeds,
                               std::vector<std::vector<Point2>>&& cells,
                               const std::vector<int>& particle_grain) {
  std::vector<Grain> grains(seeds.size());
  for (std::size_t g = 0; g < grains.size(); ++g) {
    grains[g].seed = seeds[g];
    grains[g].area = polygon_area(cells[g]);
    grains[g].polygon = std::move(cells[g]);
  }
  for (int g : particle_grain) ++grains[g].particle_count;
  return grains;
}

std::vector<double> classification_weights(const std::vector<Grain>& grains,
                                           FractionMeasure measure) {
  std::vector<double> weights(grains.size());
  for (std::size_t g = 0; g < grains.size(); ++g)
    weights[g] = measure == FractionMeasure::particle_count ? grains[g].particle_count
                                                            : grains[g].area;
  return weights;
}

// Stages 1-4: seeds, cells, particle -> grain, grain -> mineral. Fills particle_grain.
std::shared_ptr<Polycrystal> generate_polycrystal(const Lattice& lattice,
                                                  const SimulationConfig& config,
                                                  std::vector<int>& particle_grain,
                                                  const WorkMonitor& monitor) {
  const PolycrystalConfig& pc = config.polycrystal;
  const Rectangle box = lattice_rectangle(lattice);
  const SeedPoints seeds = generate_seed_points(pc, box, SeedSearch::grid, monitor);
  std::vector<std::vector<Point2>> cells = voronoi_cells_in_rectangle(seeds.points, box);
  const ParticleAssignment assignment = assign_particles(lattice, seeds.points, cells);
  particle_grain = assignment.grain;

  auto polycrystal = std::make_shared<Polycrystal>();
  polycrystal->grains = make_grains(seeds.points, std::move(cells), assignment.grain);
  const MineralClassification classes =
      classify_grains(classification_weights(polycrystal->grains, pc.fraction_measure), pc,
                      static_cast<int>(config.minerals.size()));
  for (std::size_t g = 0; g < polycrystal->grains.size(); ++g)
    polycrystal->grains[g].mineral = classes.grain_mineral[g];

  polycrystal->rng_seed = pc.seed;
  polycrystal->rng_streams = kRandomStreamsDescription;
  polycrystal->seed_trials = seeds.trials;
  polycrystal->classification_draws = classes.draws;
  polycrystal->fraction_measure = pc.fraction_measure;
  polycrystal->particles_without_polygon = assignment.without_polygon;
  polycrystal->particles_in_several_polygons = assignment.in_several_polygons;
  polycrystal->nearest_seed_disagreements = assignment.nearest_seed_disagreements;
  return polycrystal;
}

// All stages: the polycrystal, then the particles' minerals and Weibull scales (stage 5).
Specimen polycrystalline_n1(const Lattice& lattice, const SimulationConfig& config,
                            const WorkMonitor& monitor) {
  const PolycrystalConfig& pc = config.polycrystal;
  Specimen s = homogeneous_n1(lattice, 0);
  auto polycrystal = generate_polycrystal(lattice, config, s.grain, monitor);
  for (int k = 0; k < lattice.size(); ++k) s.mineral[k] = polycrystal->grains[s.grain[k]].mineral;
  if (pc.scatter_strength)
    s.strength_scale = weibull_scales(s.mineral, config.minerals, pc.weibull, pc.seed,
                                      RandomStream::strength);
  if (pc.scatter_modulus)
    s.modulus_scale = weibull_scales(s.mineral, config.minerals, pc.weibull, pc.seed,
                                     RandomStream::modulus);
  s.polycrystal = std::move(polycrystal);
  return s;
}

}  // namespace

const char* shape_name(SampleShape shape) {
  switch (shape) {
    case SampleShape::n1: return "n1";
    case SampleShape::disc: return "disc";
    case SampleShape::block: return "block";
    case SampleShape::rectangle: return "rectangle";
  }
  return "n1";
}

void validate_polycrystal(const PolycrystalConfig& config,
                          const std::vector<MineralProperties>& minerals) {
  const int mineral_count = static_cast<int>(minerals.size());
  if (!config.enabled) return validate_homogeneous_mineral(config, mineral_count);
  validate_seed_parameters(config);
  validate_classification_parameters(config, mineral_count);
  validate_weibull_moduli(minerals);
}

Specimen build_n1_specimen(const SimulationConfig& config, const WorkMonitor& monitor) {
  const Lattice lattice = n1_lattice(config.lattice, relaxation_cuts(config.sample));
  validate_polycrystal(config.polycrystal, config.minerals);
  if (!config.polycrystal.enabled)
    return homogeneous_n1(lattice, config.polycrystal.homogeneous_mineral);
  validate_seed_work(config.polycrystal, lattice_rectangle(lattice));
  return polycrystalline_n1(lattice, config, monitor);
}

Specimen cut_specimen(const Specimen& n1, const LatticeConfig& lattice, const SampleConfig& sample,
                      double flat_angle_degrees) {
  Specimen s = select_particles(n1, cut_sample(lattice_of(n1, lattice), sample, flat_angle_degrees),
                                shape_name(sample.shape));
  weaken_nearest_particle(s, sample);
  return cut_notch(s, sample);
}

Specimen cut_notch(const Specimen& specimen, const SampleConfig& sample) {
  if (!(sample.notch_length > 0.0) || specimen.size() == 0) return specimen;
  const double left = *std::min_element(specimen.x.begin(), specimen.x.end()) -
                      0.5 * specimen.spacing;  // the material's edge [m]
  std::vector<int> keep;
  for (std::size_t k = 0; k < specimen.size(); ++k) {
    const bool in_notch = specimen.x[k] < left + sample.notch_length &&
                          std::abs(specimen.y[k] - sample.weak_particle_position[1]) <
                              0.5 * specimen.spacing;
    if (!in_notch) keep.push_back(static_cast<int>(k));
  }
  return select_particles(specimen, keep, specimen.shape);
}

void weaken_nearest_particle(Specimen& specimen, const SampleConfig& sample) {
  if (sample.weak_particle_strength_factor == 1.0 || specimen.size() == 0) return;
  const auto [px, py] = sample.weak_particle_position;
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < specimen.size(); ++k)
    if (std::hypot(specimen.x[k] - px, specimen.y[k] - py) <
        std::hypot(specimen.x[nearest] - px, specimen.y[nearest] - py))
      nearest = k;
  specimen.strength_scale[nearest] *= sample.weak_particle_strength_factor;
}

double disc_flat_angle_degrees(const SimulationConfig& config) {
  const bool flattened = config.loading.test == LoadingTest::brazilian &&
                         config.sample.shape == SampleShape::disc &&
                         config.loading.brazilian_contact == BrazilianContact::flattened;
  return flattened ? config.loading.flat_loading_angle_degrees : 0.0;
}

Specimen build_specimen(const SimulationConfig& config, const WorkMonitor& monitor) {
  return cut_specimen(build_n1_specimen(config, monitor), config.lattice, config.sample,
                      disc_flat_angle_degrees(config));
}

Specimen select_particles(const Specimen& parent, const std::vector<int>& keep,
                          const std::string& shape) {
  Specimen s;
  s.shape = shape;
  s.spacing = parent.spacing;
  s.polycrystal = parent.polycrystal;
  for (int k : keep) {
    s.x.push_back(parent.x[k]);
    s.y.push_back(parent.y[k]);
    s.lattice_index.push_back(parent.lattice_index[k]);
    s.mineral.push_back(parent.mineral[k]);
    s.grain.push_back(parent.grain[k]);
    s.strength_scale.push_back(parent.strength_scale[k]);
    s.modulus_scale.push_back(parent.modulus_scale[k]);
    if (!parent.area.empty()) s.area.push_back(parent.area[k]);
  }
  return s;
}

std::vector<double> mineral_fractions(const Specimen& specimen, int mineral_count) {
  std::vector<double> f(mineral_count, 0.0);
  for (int m : specimen.mineral)
    if (m >= 0 && m < mineral_count) f[m] += 1.0;
  for (double& v : f) v /= specimen.size() ? static_cast<double>(specimen.size()) : 1.0;
  return f;
}

std::vector<double> mineral_area_fractions(const Polycrystal& polycrystal, int mineral_count) {
  std::vector<double> f(mineral_count, 0.0);
  double total = 0.0;
  for (const Grain& g : polycrystal.grains) {
    if (g.mineral >= 0 && g.mineral < mineral_count) f[g.mineral] += g.area;
    total += g.area;
  }
  for (double& v : f) v /= total > 0.0 ? total : 1.0;
  return f;
}

std::uint64_t specimen_hash(const Specimen& s) {
  Fnv1a h;
  h.add(s.shape);
  h.add(s.spacing);
  h.add(s.x), h.add(s.y), h.add(s.lattice_index), h.add(s.mineral), h.add(s.grain);
  h.add(s.strength_scale), h.add(s.modulus_scale);
  if (!s.area.empty()) h.add(s.area);  // square and hexagonal: dx^2, hashed as before
  if (s.polycrystal) {
    h.add(s.polycrystal->rng_seed);
    for (const Grain& g : s.polycrystal->grains) {
      h.add(g.seed), h.add(g.polygon), h.add(g.area), h.add(g.mineral), h.add(g.particle_count);
    }
  }
  return h.value();
}

}  // namespace rockfrac
