// Cell-linked-list neighbour search (physics.md section 6, stage 2).
//
// Cells are squares of side 2h (the kernel support) over a fixed rectangle chosen when the
// Model is built. Positions outside it are clamped to the border cells: clamping is
// 1-Lipschitz on cell indices, so two points within 2h still lie in the same or adjacent
// cells and the search stays exact; far-flying fragments only make border cells fuller.
// Binning is a stable counting sort, so each particle's neighbour row is in a fixed order
// (cell by cell, ascending index) whatever the thread count.
#pragma once

#include <vector>

#include "engine/kernel.h"
#include "engine/material.h"

namespace rockfrac {

struct CellGrid {
  double x_min = 0, y_min = 0;  // lower-left corner [m]
  double cell_size = 0;         // 2h [m]
  int nx = 0, ny = 0;           // cells per direction
  std::vector<int> cell_start;  // nx*ny + 1 offsets into cell_items
  std::vector<int> cell_items;  // item indices sorted by cell
  std::vector<int> item_cell;   // cell of each item

  // Grid covering [x_min, x_max] x [y_min, y_max] with cells of `cell_size`, able to hold
  // `capacity` items.
  CellGrid(double x_min, double x_max, double y_min, double y_max, double cell_size,
           int capacity);
  CellGrid() = default;

  int cell_x(double x) const;
  int cell_y(double y) const;
  int cell_of(double x, double y) const { return cell_y(y) * nx + cell_x(x); }

  // Bin the first `count` items of (x, y). Allocation-free within capacity.
  void bin(const double* x, const double* y, int count);
};

// Each real particle's neighbours in a fixed-stride row: j, W_ij and (dW/dr)/r.
struct NeighbourList {
  int stride = 0;                     // row capacity per particle
  std::vector<int> count;             // neighbours of particle i
  std::vector<int> index;             // j (real or ghost item index), row i at i*stride
  std::vector<double> kernel;         // W_ij [1/m^2]
  std::vector<double> gradient;       // (dW/dr)/r at r_ij [1/m^4]: grad_i W = this * x_ij
  int regrowths = 0;                  // times the rows had to grow (steady state: 0)

  void reserve(int particles, int row_capacity);
};

// Fill rows [range) of `list` with all items j != i of the grid with |x_i - x_j| < 2h.
// Returns the largest row length seen, which may exceed list.stride; rows are then
// truncated and the caller must grow the list and search again.
int find_neighbours(const CellGrid& grid, const double* x, const double* y,
                    const CubicSplineKernel& kernel, NeighbourList& list, Range range);

}  // namespace rockfrac
