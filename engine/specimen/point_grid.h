// A uniform bucket grid over a rectangle for the distance queries of the specimen generator:
// the RSA spacing check of Eq. (6) (docs/specimen.md §2) and the nearest seed of a particle (§4).
//
// Points are numbered in insertion order (0, 1, ...). Each cell keeps a singly linked list
// (head per cell, next per point), so insertion never reallocates per-cell storage.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/specimen/polygon.h"

namespace rockfrac {

class PointGrid {
 public:
  // cell_size [m] > 0; the grid covers box with ceil(width / cell_size) columns and
  // ceil(height / cell_size) rows (at least one of each).
  PointGrid(const Rectangle& box, double cell_size);

  // Adds p (which should lie in the box; outside points go to the nearest border cell) and
  // returns its number.
  int insert(const Point2& p);

  int size() const { return static_cast<int>(points_.size()); }
  const Point2& point(int id) const { return points_[id]; }
  double cell_size() const { return cell_size_; }

  // Calls visit(id, point) for every point in the cells whose column and row differ from
  // those of p's cell by at most `rings`.
  template <class Visit>
  void for_each_near(const Point2& p, int rings, Visit&& visit) const {
    const int ci = column(p[0]), cj = row(p[1]);
    for (int j = std::max(0, cj - rings); j <= std::min(rows_ - 1, cj + rings); ++j)
      for (int i = std::max(0, ci - rings); i <= std::min(columns_ - 1, ci + rings); ++i)
        for (int id = head_[j * columns_ + i]; id >= 0; id = next_[id]) visit(id, points_[id]);
  }

  // Number of the point nearest to p (p in the box), the lowest number among equidistant
  // ones; -1 if the grid is empty.
  int nearest(const Point2& p) const;

 private:
  int column(double x) const { return clamp_cell(std::floor((x - box_.x_min) / cell_size_), columns_); }
  int row(double y) const { return clamp_cell(std::floor((y - box_.y_min) / cell_size_), rows_); }
  static int clamp_cell(double index, int count) {
    return static_cast<int>(std::clamp(index, 0.0, static_cast<double>(count - 1)));
  }

  Rectangle box_;
  double cell_size_;
  int columns_, rows_;
  std::vector<int> head_;  // first point of each cell, -1 if none
  std::vector<int> next_;  // next point in the same cell, -1 at the end
  std::vector<Point2> points_;
};

}  // namespace rockfrac
