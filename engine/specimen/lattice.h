// The regular square lattice of SPH particle centres and the cuts of physics.md 2.1-2.2.
#pragma once

#include <vector>

#include "engine/config.h"
#include "engine/specimen/polygon.h"

namespace rockfrac {

// Centres at (origin_x + (i + 0.5) dx, origin_y + (j + 0.5) dx), i < nx, j < ny,
// numbered row-major: index = j * nx + i.
struct Lattice {
  int nx = 0;
  int ny = 0;
  double spacing = 0.0;   // dx [m]
  double origin_x = 0.0;  // [m]
  double origin_y = 0.0;  // [m]

  int size() const { return nx * ny; }
  double x(int index) const { return origin_x + (index % nx + 0.5) * spacing; }
  double y(int index) const { return origin_y + (index / nx + 0.5) * spacing; }
};

// The rectangle tiled by the lattice's dx x dx particle squares: [origin, origin + n dx] in
// each direction (50 x 100 mm for N1). Seeds and Voronoi cells live in it (physics.md 2.4).
Rectangle lattice_rectangle(const Lattice& lattice);

// The N1 lattice: width/dx by height/dx particles (125 x 250 at the defaults) [P].
Lattice n1_lattice(const LatticeConfig& config);

// Lattice indices inside the sample of config (ascending order). A point on the cut
// boundary (within 1e-6 dx) counts as inside.
std::vector<int> cut_sample(const Lattice& lattice, const SampleConfig& config);

}  // namespace rockfrac
