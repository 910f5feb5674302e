#include "engine/specimen/lattice.h"

#include <cmath>
#include <numbers>
#include <utility>
#include <stdexcept>

#include "engine/specimen/arrangement.h"

namespace rockfrac {

std::vector<double> relaxation_cuts(const SampleConfig& sample) {
  if (sample.shape == SampleShape::block) return {sample.block_y_min, sample.block_y_max};
  return {};
}

Lattice n1_lattice(const LatticeConfig& config, const std::vector<double>& relaxation_cuts) {
  if (!(config.spacing > 0.0)) throw std::invalid_argument("lattice spacing must be > 0");
  Lattice lattice;
  lattice.spacing = config.spacing;
  lattice.nx = static_cast<int>(std::lround(config.width / config.spacing));
  lattice.ny = static_cast<int>(std::lround(config.height / config.spacing));
  if (lattice.nx < 1 || lattice.ny < 1)
    throw std::invalid_argument("lattice must hold at least one particle in each direction");
  lattice.arrangement = config.arrangement;
  const Rectangle box = lattice_rectangle(lattice);
  if (config.rotation_degrees != 0.0) {
    PointsWithAreas rotated = rotated_points_in_bands(box, config, relaxation_cuts);
    lattice.points = std::move(rotated.points);
    lattice.areas = std::move(rotated.areas);
  } else if (config.arrangement == Arrangement::hexagonal)
    lattice.points = hexagonal_points(box, config.spacing);
  else if (config.arrangement == Arrangement::blue_noise) {
    PointsWithAreas noise = blue_noise_in_bands(box, config.spacing, config.arrangement_seed,
                                          config.relaxation_iterations, relaxation_cuts);
    lattice.points = std::move(noise.points);
    lattice.areas = std::move(noise.areas);
  }
  return lattice;
}

double splat_half_width(const LatticeConfig& config) {
  if (config.rotation_degrees == 0.0 && config.arrangement == Arrangement::square)
    return 0.5 * config.spacing;
  if (config.rotation_degrees == 0.0 && config.arrangement == Arrangement::hexagonal)
    return hexagonal_spacing(config.spacing) / std::sqrt(3.0);  // the cells' circumradius
  return 0.75 * config.spacing;
}

Rectangle lattice_rectangle(const Lattice& lattice) {
  return {lattice.origin_x, lattice.origin_y, lattice.origin_x + lattice.nx * lattice.spacing,
          lattice.origin_y + lattice.ny * lattice.spacing};
}

namespace {

// Whether (x, y) of a disc is outside its flats of loading angle 2 alpha (docs/engine.md §5.9).
bool beyond_flats(double x, double y, const SampleConfig& config, double flat_angle_degrees,
                  double spacing, double eps) {
  const double alpha = 0.5 * flat_angle_degrees * std::numbers::pi / 180.0;
  const double radius = 0.5 * config.disc_diameter;
  const double offset = std::abs(y - config.disc_centre[1]);  // from the centre line [m]
  const double flat = radius * std::cos(alpha);               // centre to flat [m]
  if (offset > flat + eps) return true;
  return offset > flat - spacing + eps &&
         std::abs(x - config.disc_centre[0]) > radius * std::sin(alpha) + eps;
}

}  // namespace

std::vector<int> cut_sample(const Lattice& lattice, const SampleConfig& config,
                            double flat_angle_degrees) {
  const double eps = 1e-6 * lattice.spacing;  // boundary tolerance [m]
  const double cx = lattice.origin_x + 0.5 * lattice.nx * lattice.spacing;
  const double cy = lattice.origin_y + 0.5 * lattice.ny * lattice.spacing;
  std::vector<int> keep;
  for (int k = 0; k < lattice.size(); ++k) {
    const double x = lattice.x(k), y = lattice.y(k);
    bool inside = false;
    switch (config.shape) {
      case SampleShape::n1: inside = true; break;
      case SampleShape::disc: {
        const double r = std::hypot(x - config.disc_centre[0], y - config.disc_centre[1]);
        inside = r <= 0.5 * config.disc_diameter + eps &&
                 !(flat_angle_degrees > 0.0 &&
                   beyond_flats(x, y, config, flat_angle_degrees, lattice.spacing, eps));
        break;
      }
      case SampleShape::block:
        inside = y >= config.block_y_min - eps && y < config.block_y_max - eps;
        break;
      case SampleShape::rectangle:
        inside = std::abs(x - cx) <= 0.5 * config.rectangle_width + eps &&
                 std::abs(y - cy) <= 0.5 * config.rectangle_height + eps;
        break;
    }
    if (inside) keep.push_back(k);
  }
  return keep;
}

}  // namespace rockfrac
