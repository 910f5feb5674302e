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

#include <cmath>
#include <cstddef>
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

// Each real particle's neighbours within 2h: j and W_ij, ascending j. A neighbour row is a
// subset of its candidate row, so a stride >= the candidates' stride never overflows.
struct NeighbourList {
  int stride = 0;                     // row capacity per particle
  std::vector<int> count;             // neighbours of particle i
  std::vector<int> index;             // j (real or ghost item index), row i at i*stride
  std::vector<double> kernel;         // W_ij [1/m^2]
  int regrowths = 0;                  // times the rows had to grow (steady state: 0)

  void reserve(int particles, int row_capacity);
};

// Rows [range) of `rows`: every binned item j != i with |x_i - x_j| < radius, ascending j.
// Returns the longest row found, which may exceed rows.stride: rows are then truncated and
// the caller must grow them and search again.
int find_candidates(const CellGrid& grid, const double* x, const double* y, double radius,
                    IndexRows& rows, Range range);

// Neighbour row i: the candidates of i closer than the kernel support 2h (r^2 < (2h)^2),
// stored with W_ij in ascending j (candidate rows are ascending) and handed, as they are
// found, to on_pair(j, dx, dy, w, gradient) with (dx, dy) = x_i - x_j [m], w = W_ij [1/m^2]
// and gradient = (dW/dr)/r [1/m^4], so that grad_i W_ij = gradient * (dx, dy). The pair sums of
// randles_libersky and of the artificial stress select as they sum, reading each candidate's
// position once (issue 12); the default pair sums and bonet_lok's pre-pass select first and sum
// four pairs at a time (stages.cpp). Needs list.stride >= candidates.stride.
// The kernel is taken by value: a local copy that the row's stores cannot alias, so its
// constants stay in registers. Always inlined, so that it and on_pair are compiled for the
// caller's instruction set (stages.cpp's AVX2 variant).
template <class OnPair>
[[gnu::always_inline]] inline void select_row(const IndexRows& candidates, const double* x,
                                              const double* y, const CubicSplineKernel kernel,
                                              NeighbourList& list, int i, OnPair&& on_pair) {
  const double support2 = kernel.support() * kernel.support();
  const int* cand = candidates.index.data() + static_cast<std::size_t>(i) * candidates.stride;
  const int cand_count = candidates.count[i];
  int* row = list.index.data() + static_cast<std::size_t>(i) * list.stride;
  double* row_kernel = list.kernel.data() + static_cast<std::size_t>(i) * list.stride;
  const double xi = x[i], yi = y[i];
  int found = 0;
  for (int k = 0; k < cand_count; ++k) {
    const int j = cand[k];
    const double dx = xi - x[j], dy = yi - y[j];
    const double r2 = dx * dx + dy * dy;
    if (r2 >= support2) continue;
    double w, gradient;
    kernel.evaluate(std::sqrt(r2), w, gradient);
    row[found] = j;
    row_kernel[found] = w;
    ++found;
    on_pair(j, dx, dy, w, gradient);
  }
  list.count[i] = found;
}

// Neighbour rows [range) alone (select_row without pair work). Needs list.stride >=
// candidates.stride.
void select_neighbours(const IndexRows& candidates, const double* x, const double* y,
                       const CubicSplineKernel& kernel, NeighbourList& list, Range range);

}  // namespace rockfrac
