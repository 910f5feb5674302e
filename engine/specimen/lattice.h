// The SPH particle centres of N1 (the square lattice [P] or another arrangement) and the
// cuts of docs/specimen.md §1 and §7.
#pragma once

#include <vector>

#include "engine/config.h"
#include "engine/specimen/polygon.h"

namespace rockfrac {

// The square arrangement [P]: centres at (origin_x + (i + 0.5) dx, origin_y + (j + 0.5) dx),
// i < nx, j < ny, numbered row-major: index = j * nx + i. The other arrangements
// (arrangement.h) list their centres in `points`; nx dx by ny dx is then only the rectangle
// they fill, and a centre's index is its position in `points`.
struct Lattice {
  int nx = 0;
  int ny = 0;
  double spacing = 0.0;   // dx [m]; every arrangement gives each particle the area dx^2
  double origin_x = 0.0;  // [m]
  double origin_y = 0.0;  // [m]
  Arrangement arrangement = Arrangement::square;
  std::vector<Point2> points;  // centres of non-square arrangements [m]; empty for square
  std::vector<double> areas;   // particle areas [m^2] where they are not dx^2 (blue noise)

  bool is_square() const { return points.empty(); }
  int size() const { return is_square() ? nx * ny : static_cast<int>(points.size()); }
  double x(int index) const {
    return is_square() ? origin_x + (index % nx + 0.5) * spacing : points[index][0];
  }
  double y(int index) const {
    return is_square() ? origin_y + (index / nx + 0.5) * spacing : points[index][1];
  }
};

// The rectangle tiled by the lattice's dx x dx particle squares: [origin, origin + n dx] in
// each direction (50 x 100 mm for N1). Seeds and Voronoi cells live in it (docs/specimen.md §2).
Rectangle lattice_rectangle(const Lattice& lattice);

// The N1 lattice: width/dx by height/dx particles (125 x 250 at the defaults) [P] on the
// square arrangement, or the centres of config.arrangement filling the same rectangle.
// relaxation_cuts: heights [m] the blue noise is relaxed between (blue_noise_in_bands), and
// the rotated arrangement gets flat faces at (rotated_points_in_bands, rotation_degrees != 0).
Lattice n1_lattice(const LatticeConfig& config, const std::vector<double>& relaxation_cuts = {});

// Half the side of the square a frame draws for each particle [m], centred on it (render/splat.h
// keeps, per pixel, the nearest centre, so where squares overlap each particle shows its exact
// Voronoi cell): large enough that intact material shows no gaps. The square lattice: dx/2, the
// cells tile exactly [P]; the hexagonal lattice: its cells' circumradius a / sqrt(3) = 0.620 dx,
// a = dx sqrt(2 / sqrt(3)) its spacing; rotated arrangements (their relaxed face bands
// included) and blue noise: 0.75 dx, above the reach of their cells [DEFAULT].
double splat_half_width(const LatticeConfig& config);

// The heights a sample needs flat faces at: the block's y_min and y_max (the platen faces).
std::vector<double> relaxation_cuts(const SampleConfig& sample);

// Lattice indices inside the sample of config (ascending order). A point on the cut
// boundary (within 1e-6 dx) counts as inside. flat_angle_degrees > 0 cuts two flats into the
// disc (the flattened Brazilian disc, docs/engine.md §5.9): loading angle 2 alpha, the flats at
// |y - y_c| = R cos(alpha), and the particles within dx of a flat kept only where
// |x - x_c| <= R sin(alpha), so that the outermost row is the flat's width 2 R sin(alpha).
std::vector<int> cut_sample(const Lattice& lattice, const SampleConfig& config,
                            double flat_angle_degrees = 0.0);

}  // namespace rockfrac
