// Particle -> grain assignment (docs/specimen.md §4).
//
// [P] A particle takes the grain whose clipped polygon contains its centre, by the crossing
// test (polygon.h). Each polygon is tested only against the lattice particles in its bounding
// box (widened by one lattice index for rounding), which is the grid that makes it fast.
// A particle in no polygon or in several (possible only numerically, on an edge) falls back to
// its nearest seed: Voronoi membership by definition, ties to the lowest seed index. Such cases
// are counted. Every particle is also cross-checked against its nearest seed.
#pragma once

#include <vector>

#include "engine/specimen/lattice.h"
#include "engine/specimen/polygon.h"

namespace rockfrac {

struct ParticleAssignment {
  std::vector<int> grain;              // grain per lattice particle (row-major lattice index)
  int without_polygon = 0;             // in no polygon: nearest seed used
  int in_several_polygons = 0;         // in more than one polygon: nearest seed used
  int nearest_seed_disagreements = 0;  // particles whose crossing-test grain is not the nearest seed
};

ParticleAssignment assign_particles(const Lattice& lattice, const std::vector<Point2>& seeds,
                                    const std::vector<std::vector<Point2>>& cells);

// Index of the seed nearest to every lattice particle (lowest index on ties).
std::vector<int> nearest_seeds(const Lattice& lattice, const std::vector<Point2>& seeds);

}  // namespace rockfrac
