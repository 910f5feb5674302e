#include "engine/specimen/specimen.h"

#include <stdexcept>

#include "engine/specimen/lattice.h"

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
  return s;
}

const char* shape_name(SampleShape shape) {
  switch (shape) {
    case SampleShape::n1: return "n1";
    case SampleShape::disc: return "disc";
    case SampleShape::block: return "block";
    case SampleShape::rectangle: return "rectangle";
  }
  return "n1";
}

}  // namespace

Specimen build_specimen(const SimulationConfig& config) {
  const Lattice lattice = n1_lattice(config.lattice);
  const int mineral_count = static_cast<int>(config.minerals.size());
  if (config.polycrystal.enabled)
    throw std::invalid_argument("polycrystal generation is not available in this build");
  const int m = config.polycrystal.homogeneous_mineral;
  if (m < 0 || m >= mineral_count)
    throw std::invalid_argument("polycrystal.homogeneous_mineral = " + std::to_string(m) +
                                " is not a mineral index (0.." +
                                std::to_string(mineral_count - 1) + ")");
  const Specimen n1 = homogeneous_n1(lattice, m);
  return select_particles(n1, cut_sample(lattice, config.sample), shape_name(config.sample.shape));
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

}  // namespace rockfrac
