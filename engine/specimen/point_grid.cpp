#include "engine/specimen/point_grid.h"

#include <limits>
#include <stdexcept>

namespace rockfrac {

PointGrid::PointGrid(const Rectangle& box, double cell_size) : box_(box), cell_size_(cell_size) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("point grid: cell size must be > 0");
  columns_ = std::max(1, static_cast<int>(std::ceil(box.width() / cell_size)));
  rows_ = std::max(1, static_cast<int>(std::ceil(box.height() / cell_size)));
  head_.assign(static_cast<std::size_t>(columns_) * rows_, -1);
}

int PointGrid::insert(const Point2& p) {
  const int id = size();
  const int cell = row(p[1]) * columns_ + column(p[0]);
  points_.push_back(p);
  next_.push_back(head_[cell]);
  head_[cell] = id;
  return id;
}

int PointGrid::nearest(const Point2& p) const {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  const auto consider = [&](int id, const Point2& q) {
    const double dx = q[0] - p[0], dy = q[1] - p[1];
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_d2 || (d2 == best_d2 && id < best)) best = id, best_d2 = d2;
  };
  const int max_rings = std::max(columns_, rows_);
  const int ci = column(p[0]), cj = row(p[1]);
  for (int r = 0; r <= max_rings; ++r) {
    // Cells at Chebyshev cell distance exactly r from p's cell.
    for (int j = cj - r; j <= cj + r; ++j) {
      if (j < 0 || j >= rows_) continue;
      const bool edge_row = (j == cj - r || j == cj + r);
      for (int i = ci - r; i <= ci + r; i += (edge_row ? 1 : 2 * r)) {
        if (i >= 0 && i < columns_)
          for (int id = head_[j * columns_ + i]; id >= 0; id = next_[id]) consider(id, points_[id]);
        if (r == 0) break;
      }
    }
    // Every point beyond ring r is at least r cells from p; the factor keeps a margin for the
    // rounding of p's cell index, and equality goes on searching so ties keep the lowest id.
    const double reach = r * cell_size_ * (1.0 - 1e-9);
    if (best >= 0 && best_d2 < reach * reach) break;
  }
  return best;
}

}  // namespace rockfrac
