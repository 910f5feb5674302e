// Particle arrangements other than the paper's square lattice (docs/discretisation.md).
//
// Every arrangement fills the N1 rectangle with centres that each stand for the area dx^2
// (the SPH mass is rho dx^2 for every particle, engine/model.cpp):
//   hexagonal   triangular lattice, spacing a = dx sqrt(2/sqrt 3) = 1.0746 dx, row pitch
//               b = (sqrt 3 / 2) a = 0.9306 dx, so a b = dx^2; alternate rows shifted by a/2;
//               round(W/a) columns and round(H/b) rows, centred in the rectangle.
//   blue_noise  nx ny centres (the square count, so the mean area is exactly dx^2): one per
//               lattice square at a uniform random position (std::mt19937_64, arrangement_seed),
//               then Lloyd iterations x_k <- centroid of its Voronoi cell clipped to the
//               rectangle (Lloyd 1982; Du, Faber and Gunzburger 1999): the cells' areas even out
//               towards dx^2 and the centres keep a minimum distance (blue noise), with no
//               global lattice direction.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/config.h"
#include "engine/specimen/polygon.h"

namespace rockfrac {

// The hexagonal lattice's nearest-neighbour spacing a = dx sqrt(2 / sqrt 3) = 1.0746 dx [m],
// so that its site area (sqrt 3 / 2) a^2 is dx^2.
double hexagonal_spacing(double spacing);
// Its row pitch b = (sqrt 3 / 2) a = 0.9306 dx [m].
double hexagonal_row_pitch(double spacing);

std::vector<Point2> hexagonal_points(const Rectangle& box, double spacing);

std::vector<Point2> blue_noise_points(const Rectangle& box, double spacing, std::uint64_t seed,
                                      int relaxation_iterations);

// Blue noise relaxed separately in the horizontal bands of box between the heights `cuts`
// [m] (those strictly inside it), each particle with the area of its Voronoi cell in its band.
// A block cut along a band edge then has flat faces, as the N1 edges do (the centroids of the
// cells along a straight edge line up about dx/2 inside it); cut through the relaxed interior
// instead, its faces would be rough to +-dx/2, and the mirror ghosts of the flat platens
// (docs/engine.md §5.4) would leave gaps that make the contact compliant (docs/discretisation.md).
struct PointsWithAreas {
  std::vector<Point2> points;  // [m], band by band
  std::vector<double> areas;   // [m^2]
};
PointsWithAreas blue_noise_in_bands(const Rectangle& box, double spacing, std::uint64_t seed,
                              int relaxation_iterations, std::vector<double> cuts);

// The arrangement of config rotated by config.rotation_degrees (counter-clockwise) about the
// centre of box, with flat faces at the band edges (box's y_min and y_max and the heights
// `cuts` inside it), each particle with the area of its Voronoi cell in its band:
//   1. config.arrangement is generated unrotated over box grown by a whole number of dx on each
//      side until it holds the circle round box (so box is inside it at any angle; the square
//      lattice's sites are box's own at theta = 0);
//   2. each centre p goes to c + R(theta) (p - c), c = the centre of box;
//   3. per band [y_lo, y_hi): the rotated centres with y_lo + 0.8 dx <= y < y_hi - 0.8 dx are kept,
//      and one straight row of round(W/dx) centres spaced W/round(W/dx) is put at
//      y_lo + dx/2 and one at y_hi - dx/2 (a single row where the band is under 2 dx high).
// Cut through the rotated lattice, a face would be rough to about dx/2 (the lattice rows
// meet it at theta), and the flat platens' mirror ghosts (docs/engine.md §5.4) would see a
// compliant layer, as they did for blue noise (docs/discretisation.md); the straight row
// mirrors to a row dx from it, as on the square lattice. The rotated interior starts 0.3 dx or
// more from the row, unevenly, so the masses come from the Voronoi areas.
PointsWithAreas rotated_points_in_bands(const Rectangle& box, const LatticeConfig& config,
                                        std::vector<double> cuts);

// Area of each point's Voronoi cell clipped to box [m^2]: the blue-noise particle areas (their
// cells stay within 5-6 % rms of dx^2 however long Lloyd runs, docs/discretisation.md, so
// each particle carries its own area instead of dx^2). They sum to the box area.
std::vector<double> voronoi_areas(const std::vector<Point2>& points, const Rectangle& box);

// Spread of the Voronoi cell areas (clipped to box) of points against the target area [m^2]:
// the largest |A_k / target - 1| and the standard deviation of A_k / target.
struct AreaSpread {
  double max_deviation = 0.0;   // [-]
  double std_deviation = 0.0;   // [-]
  double mean_ratio = 0.0;      // mean A_k / target [-]
};
AreaSpread voronoi_area_spread(const std::vector<Point2>& points, const Rectangle& box,
                               double target_area);

}  // namespace rockfrac
