#include "engine/specimen/assignment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/specimen/point_grid.h"

namespace rockfrac {

namespace {

// Lattice indices i with centre coordinate origin + (i + 0.5) dx in [lo, hi], widened by one.
std::pair<int, int> index_range(double lo, double hi, double origin, double dx, int count) {
  const int first = static_cast<int>(std::ceil((lo - origin) / dx - 0.5)) - 1;
  const int last = static_cast<int>(std::floor((hi - origin) / dx - 0.5)) + 1;
  return {std::max(first, 0), std::min(last, count - 1)};
}

Rectangle bounding_box(const std::vector<Point2>& polygon) {
  Rectangle box{polygon[0][0], polygon[0][1], polygon[0][0], polygon[0][1]};
  for (const Point2& q : polygon) {
    box.x_min = std::min(box.x_min, q[0]), box.x_max = std::max(box.x_max, q[0]);
    box.y_min = std::min(box.y_min, q[1]), box.y_max = std::max(box.y_max, q[1]);
  }
  return box;
}

Point2 centre(const Lattice& lattice, int k) { return {lattice.x(k), lattice.y(k)}; }

}  // namespace

std::vector<int> nearest_seeds(const Lattice& lattice, const std::vector<Point2>& seeds) {
  const Rectangle box = lattice_rectangle(lattice);
  // Cells of the mean seed spacing hold about one seed each.
  PointGrid grid(box, std::sqrt(box.area() / std::max<std::size_t>(seeds.size(), 1)));
  for (const Point2& s : seeds) grid.insert(s);
  std::vector<int> nearest(lattice.size());
  for (int k = 0; k < lattice.size(); ++k) nearest[k] = grid.nearest(centre(lattice, k));
  return nearest;
}

namespace {

// Calls visit(k) for every lattice particle k whose centre may lie in box (a superset).
// Square lattice: the index ranges of the box; other arrangements: a bucket grid of the
// centres with cells of dx, searched over the rings that cover the box.
class CentreIndex {
 public:
  explicit CentreIndex(const Lattice& lattice)
      : lattice_(lattice), grid_(lattice_rectangle(lattice), lattice.spacing) {
    if (lattice.is_square()) return;
    for (int k = 0; k < lattice.size(); ++k) grid_.insert(centre(lattice, k));  // id = k
  }

  template <class Visit>
  void for_each_in(const Rectangle& box, Visit&& visit) const {
    if (!lattice_.is_square()) {
      const Point2 middle{0.5 * (box.x_min + box.x_max), 0.5 * (box.y_min + box.y_max)};
      const double half = 0.5 * std::max(box.width(), box.height());
      const int rings = static_cast<int>(std::ceil(half / grid_.cell_size())) + 1;
      grid_.for_each_near(middle, rings, [&](int k, const Point2&) { visit(k); });
      return;
    }
    const Lattice& l = lattice_;
    const auto [i0, i1] = index_range(box.x_min, box.x_max, l.origin_x, l.spacing, l.nx);
    const auto [j0, j1] = index_range(box.y_min, box.y_max, l.origin_y, l.spacing, l.ny);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) visit(j * l.nx + i);
  }

 private:
  const Lattice& lattice_;
  PointGrid grid_;
};

}  // namespace

ParticleAssignment assign_particles(const Lattice& lattice, const std::vector<Point2>& seeds,
                                    const std::vector<std::vector<Point2>>& cells) {
  if (cells.size() != seeds.size())
    throw std::invalid_argument("assign_particles: one cell per seed is needed");
  ParticleAssignment result;
  result.grain.assign(lattice.size(), -1);
  std::vector<int> hits(lattice.size(), 0);
  const CentreIndex centres(lattice);
  for (std::size_t g = 0; g < cells.size(); ++g) {
    if (cells[g].size() < 3) continue;
    centres.for_each_in(bounding_box(cells[g]), [&](int k) {
      if (crossing_test(cells[g], centre(lattice, k))) ++hits[k], result.grain[k] = static_cast<int>(g);
    });
  }
  const std::vector<int> nearest = nearest_seeds(lattice, seeds);
  for (int k = 0; k < lattice.size(); ++k) {
    if (hits[k] == 1) {
      result.nearest_seed_disagreements += result.grain[k] != nearest[k];
      continue;
    }
    (hits[k] == 0 ? result.without_polygon : result.in_several_polygons) += 1;
    result.grain[k] = nearest[k];
  }
  return result;
}

}  // namespace rockfrac
