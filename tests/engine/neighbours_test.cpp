// Acceptance 2 (issue 2): the cell-list search returns exactly the brute-force pair set.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "engine/neighbours.h"

namespace rockfrac {
namespace {

TEST(NeighbourSearch, EqualsBruteForceOnTenThousandRandomParticles) {
  const int n = 10000;
  const double h = 0.4e-3;
  const CubicSplineKernel kernel(h);
  std::mt19937_64 rng(7);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<double> x(n), y(n);
  // 40 x 40 mm box; the grid covers only the central 30 x 30 mm, so ~44% of the points are
  // clamped into border cells: the search must stay exact there too.
  for (int i = 0; i < n; ++i) {
    x[i] = uniform(0.0, 40e-3);
    y[i] = uniform(0.0, 40e-3);
  }
  // Candidates within 2h + 0.2h (the Verlet skin), then the neighbours within 2h.
  const double radius = 2.2 * h;
  CellGrid grid(5e-3, 35e-3, 5e-3, 35e-3, radius, n);
  grid.bin(x.data(), y.data(), n);
  IndexRows candidates;
  candidates.reserve(n, 64);
  ASSERT_LE(find_candidates(grid, x.data(), y.data(), radius, candidates, Range{0, n}), 64);
  NeighbourList list;
  list.reserve(n, 64);
  select_neighbours(candidates, x.data(), y.data(), kernel, list, Range{0, n});
  for (int i = 0; i < n; ++i)  // rows are canonical: ascending j
    for (int k = 1; k < list.count[i]; ++k)
      ASSERT_LT(list.index[i * list.stride + k - 1], list.index[i * list.stride + k]);

  std::set<std::pair<int, int>> found, expected;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < list.count[i]; ++k) found.insert({i, list.index[i * list.stride + k]});
  const double support2 = 4 * h * h;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j && (x[i] - x[j]) * (x[i] - x[j]) + (y[i] - y[j]) * (y[i] - y[j]) < support2)
        expected.insert({i, j});
  EXPECT_GT(expected.size(), 10000u);  // the test is not vacuous: ~3 neighbours each
  EXPECT_EQ(found, expected);
}

TEST(NeighbourSearch, RowsAreInAscendingOrderWithinACell) {
  // Binning is a stable counting sort: items of one cell appear in ascending index order.
  std::vector<double> x = {1e-4, 2e-4, 1.5e-4, 9e-3}, y = {1e-4, 1e-4, 2e-4, 9e-3};
  CellGrid grid(0, 1e-2, 0, 1e-2, 8e-4, 4);
  grid.bin(x.data(), y.data(), 4);
  const int c = grid.cell_of(1e-4, 1e-4);
  ASSERT_EQ(grid.cell_start[c + 1] - grid.cell_start[c], 3);
  EXPECT_EQ(grid.cell_items[grid.cell_start[c]], 0);
  EXPECT_EQ(grid.cell_items[grid.cell_start[c] + 1], 1);
  EXPECT_EQ(grid.cell_items[grid.cell_start[c] + 2], 2);
}

}  // namespace
}  // namespace rockfrac
