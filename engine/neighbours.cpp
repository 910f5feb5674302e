#include "engine/neighbours.h"

#include <algorithm>
#include <cmath>

namespace rockfrac {

CellGrid::CellGrid(double x_lo, double x_hi, double y_lo, double y_hi, double size,
                   int capacity)
    : x_min(x_lo), y_min(y_lo), cell_size(size) {
  nx = std::max(1, static_cast<int>(std::ceil((x_hi - x_lo) / size)));
  ny = std::max(1, static_cast<int>(std::ceil((y_hi - y_lo) / size)));
  cell_start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  cell_items.assign(capacity, 0);
  item_cell.assign(capacity, 0);
}

int CellGrid::cell_x(double x) const {
  const double c = std::floor((x - x_min) / cell_size);
  return c < 0 ? 0 : (c >= nx ? nx - 1 : static_cast<int>(c));
}

int CellGrid::cell_y(double y) const {
  const double c = std::floor((y - y_min) / cell_size);
  return c < 0 ? 0 : (c >= ny ? ny - 1 : static_cast<int>(c));
}

void CellGrid::bin(const double* x, const double* y, const int* items, int count) {
  std::fill(cell_start.begin(), cell_start.end(), 0);
  for (int k = 0; k < count; ++k) {
    item_cell[k] = cell_of(x[items[k]], y[items[k]]);
    ++cell_start[item_cell[k] + 1];
  }
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  // cell_start[c] is used as the running cursor of cell c - 1 and restored afterwards.
  for (int k = 0; k < count; ++k) cell_items[cell_start[item_cell[k]]++] = items[k];
  for (std::size_t c = cell_start.size() - 1; c > 0; --c) cell_start[c] = cell_start[c - 1];
  cell_start[0] = 0;
}

void CellGrid::bin(const double* x, const double* y, int count) {
  std::fill(cell_start.begin(), cell_start.end(), 0);
  for (int k = 0; k < count; ++k) {
    item_cell[k] = cell_of(x[k], y[k]);
    ++cell_start[item_cell[k] + 1];
  }
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  for (int k = 0; k < count; ++k) cell_items[cell_start[item_cell[k]]++] = k;
  for (std::size_t c = cell_start.size() - 1; c > 0; --c) cell_start[c] = cell_start[c - 1];
  cell_start[0] = 0;
}

void IndexRows::reserve(int rows, int row_capacity) {
  stride = row_capacity;
  count.assign(rows, 0);
  index.assign(static_cast<std::size_t>(rows) * row_capacity, 0);
}

void NeighbourList::reserve(int particles, int row_capacity) {
  stride = row_capacity;
  count.assign(particles, 0);
  const std::size_t size = static_cast<std::size_t>(particles) * row_capacity;
  index.assign(size, 0);
  kernel.assign(size, 0.0);
}

int find_candidates(const CellGrid& grid, const double* x, const double* y, double radius,
                    IndexRows& rows, Range range) {
  const double radius2 = radius * radius;
  int longest = 0;
#pragma omp parallel for schedule(static) reduction(max : longest)
  for (int i = range.begin; i < range.end; ++i) {
    const int cx = grid.cell_x(x[i]), cy = grid.cell_y(y[i]);
    int* row = rows.index.data() + static_cast<std::size_t>(i) * rows.stride;
    int found = 0;
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, grid.ny - 1); ++gy)
      for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, grid.nx - 1); ++gx) {
        const int c = gy * grid.nx + gx;
        for (int s = grid.cell_start[c]; s < grid.cell_start[c + 1]; ++s) {
          const int j = grid.cell_items[s];
          const double dx = x[i] - x[j], dy = y[i] - y[j];
          if (j == i || dx * dx + dy * dy >= radius2) continue;
          if (found < rows.stride) row[found] = j;
          ++found;
        }
      }
    rows.count[i] = std::min(found, rows.stride);
    std::sort(row, row + rows.count[i]);
    longest = std::max(longest, found);
  }
  return longest;
}

void select_neighbours(const IndexRows& candidates, const double* x, const double* y,
                       const CubicSplineKernel& kernel, NeighbourList& list, Range range) {
#pragma omp parallel for schedule(static)
  for (int i = range.begin; i < range.end; ++i)
    select_row(candidates, x, y, kernel, list, i, [](int, double, double, double, double) {});
}

}  // namespace rockfrac
