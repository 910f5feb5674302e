// Neighbour search (docs/engine.md §6, stage 2): a cell-linked list builds Verlet candidate
// rows (all items within 2h + skin), rebuilt only when particles may have moved far enough
// to bring a new pair within 2h; every step keeps the candidates closer than 2h.
//
// Cells are squares of side >= the search radius over a fixed rectangle chosen when the Model
// is built. Positions outside it are clamped to the border cells: clamping is 1-Lipschitz on
// cell indices, so two points within the radius still lie in the same or adjacent cells and
// the search stays exact; far-flying fragments only make border cells fuller.
//
// Rows are sorted by item index. Each step's neighbour row therefore holds exactly the items
// within 2h in ascending order, whenever the candidates were built: results do not depend on
// the skin, the rebuild history (a resumed run rebuilds at once) or the thread count.
#pragma once

#include <vector>

#include "engine/kernel.h"
#include "engine/material.h"

namespace rockfrac {

struct CellGrid {
  double x_min = 0, y_min = 0;  // lower-left corner [m]
  double cell_size = 0;         // >= the search radius [m]
  int nx = 0, ny = 0;           // cells per direction
  std::vector<int> cell_start;  // nx*ny + 1 offsets into cell_items
  std::vector<int> cell_items;  // item indices sorted by cell
  std::vector<int> item_cell;   // cell of each binned item

  // Grid covering [x_min, x_max] x [y_min, y_max] with cells of `cell_size`, able to hold
  // `capacity` items.
  CellGrid(double x_min, double x_max, double y_min, double y_max, double cell_size,
           int capacity);
  CellGrid() = default;

  int cell_x(double x) const;
  int cell_y(double y) const;
  int cell_of(double x, double y) const { return cell_y(y) * nx + cell_x(x); }

  // Bin the listed items (indices into x, y). Allocation-free within capacity. A stable
  // counting sort: items of one cell keep the order of `items`.
  void bin(const double* x, const double* y, const int* items, int count);
  // Bin items 0 .. count-1.
  void bin(const double* x, const double* y, int count);
};

// Fixed-stride rows of item indices: row i holds count[i] entries at i * stride.
struct IndexRows {
  int stride = 0;
  std::vector<int> count;
  std::vector<int> index;
  void reserve(int rows, int row_capacity);
};

// Each real particle's neighbours within 2h: j, W_ij and (dW/dr)/r, ascending j.
struct NeighbourList {
  int stride = 0;                     // row capacity per particle
  std::vector<int> count;             // neighbours of particle i
  std::vector<int> index;             // j (real or ghost item index), row i at i*stride
  std::vector<double> kernel;         // W_ij [1/m^2]
  std::vector<double> gradient;       // (dW/dr)/r at r_ij [1/m^4]: grad_i W = this * x_ij
  int regrowths = 0;                  // times the rows had to grow (steady state: 0)

  void reserve(int particles, int row_capacity);
};

// Rows [range) of `rows`: every binned item j != i with |x_i - x_j| < radius, ascending j.
// Returns the longest row found, which may exceed rows.stride: rows are then truncated and
// the caller must grow them and search again.
int find_candidates(const CellGrid& grid, const double* x, const double* y, double radius,
                    IndexRows& rows, Range range);

// Neighbour rows [range): the candidates closer than the kernel support 2h, with W_ij and
// (dW/dr)/r. Candidate rows are ascending, so neighbour rows are too. Returns the longest row.
int select_neighbours(const IndexRows& candidates, const double* x, const double* y,
                      const CubicSplineKernel& kernel, NeighbourList& list, Range range);

}  // namespace rockfrac
