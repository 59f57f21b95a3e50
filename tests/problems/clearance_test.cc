#include "trajbench/problems/clearance.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

// The largest r <= 254 such that every cell within Chebyshev distance r of `cell` is a
// member (cells outside the box are not), or -1: by testing the blocks of growing radius.
template <int Dim>
int BruteForceRadius(const CellGrid<Dim>& grid, const Cell<Dim>& cell) {
  if (!grid.Contains(cell)) return -1;
  for (int r = 1; r <= 254; ++r) {
    Cell<Dim> offset;
    offset.fill(-r);
    while (true) {
      Cell<Dim> n;
      for (int axis = 0; axis < Dim; ++axis) n[axis] = cell[axis] + offset[axis];
      if (!grid.Contains(n)) return r - 1;
      int axis = 0;
      while (axis < Dim && ++offset[axis] > r) offset[axis++] = -r;
      if (axis == Dim) break;
    }
  }
  return 254;
}

template <int Dim>
void ExpectRadiiMatchBruteForce(const Cell<Dim>& size, double blocked_share, std::uint64_t seed) {
  Rng rng(seed);
  CellGrid<Dim> grid(size, {}, [] {
    typename CellGrid<Dim>::Point ones;
    ones.fill(1.0);
    return ones;
  }());
  for (std::int64_t i = 0; i < grid.cell_count(); ++i)
    grid.Set(grid.CellAt(i), !rng.Bernoulli(blocked_share));
  const ClearanceGrid<Dim> clearance(grid);
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) {
    const Cell<Dim> cell = grid.CellAt(i);
    ASSERT_EQ(clearance.Radius(cell), BruteForceRadius<Dim>(grid, cell))
        << ::testing::PrintToString(cell);
  }
  Cell<Dim> outside{};
  outside[0] = -1;
  EXPECT_EQ(clearance.Radius(outside), -1);
  outside[0] = size[0];
  EXPECT_EQ(clearance.Radius(outside), -1);
}

TEST(ClearanceGrid, FullGridRadiusIsTheDistanceToTheBorder) {
  CellGrid<2> grid({5, 7}, {0, 0}, {1, 1});
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) grid.Set(grid.CellAt(i));
  const ClearanceGrid<2> clearance(grid);
  EXPECT_EQ(clearance.Radius({0, 0}), 0);
  EXPECT_EQ(clearance.Radius({1, 3}), 1);
  EXPECT_EQ(clearance.Radius({2, 3}), 2);
  EXPECT_EQ(clearance.Radius({2, 5}), 1);
  EXPECT_EQ(clearance.Radius({5, 0}), -1);
}

TEST(ClearanceGrid, RandomGridsMatchBruteForce) {
  ExpectRadiiMatchBruteForce<2>({31, 23}, 0.02, 1);
  ExpectRadiiMatchBruteForce<2>({40, 40}, 0.002, 2);
  ExpectRadiiMatchBruteForce<2>({17, 9}, 0.3, 3);
  ExpectRadiiMatchBruteForce<3>({13, 11, 9}, 0.01, 4);
  ExpectRadiiMatchBruteForce<3>({12, 12, 12}, 0.0005, 5);
}

TEST(ClearanceGrid, RadiusIsCappedAt254) {
  CellGrid<2> grid({600, 600}, {0, 0}, {1, 1});
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) grid.Set(grid.CellAt(i));
  const ClearanceGrid<2> clearance(grid);
  EXPECT_EQ(clearance.Radius({300, 300}), 254);
  EXPECT_EQ(clearance.Radius({3, 300}), 3);
}

}  // namespace
}  // namespace trajbench
