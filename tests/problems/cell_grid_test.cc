#include "trajbench/problems/cell_grid.h"

#include <gtest/gtest.h>

namespace trajbench {
namespace {

TEST(CellGrid, MembershipIsOneBitPerCell) {
  CellGrid<3> grid({7, 5, 3}, {0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(grid.cell_count(), 105);
  EXPECT_EQ(grid.MemoryBytes(), 16u);  // 105 bits in two 64-bit words
  EXPECT_EQ(grid.Count(), 0);
  grid.Set({6, 4, 2});
  grid.Set({0, 0, 0});
  grid.Set({3, 2, 1});
  grid.Set({3, 2, 1}, false);
  EXPECT_TRUE(grid.Contains({6, 4, 2}));
  EXPECT_TRUE(grid.Contains({0, 0, 0}));
  EXPECT_FALSE(grid.Contains({3, 2, 1}));
  EXPECT_EQ(grid.Count(), 2);
  // Out of the box is never a member, on any side.
  for (const Cell<3>& outside : {Cell<3>{-1, 0, 0}, Cell<3>{7, 4, 2}, Cell<3>{6, 5, 2},
                                 Cell<3>{6, 4, 3}, Cell<3>{0, -1, 0}, Cell<3>{0, 0, -2}}) {
    EXPECT_FALSE(grid.InRange(outside));
    EXPECT_FALSE(grid.Contains(outside));
  }
  EXPECT_EQ(grid.LinearIndex({6, 4, 2}), 104);
  EXPECT_EQ(grid.CellAt(104), (Cell<3>{6, 4, 2}));
}

TEST(CellGrid, RealCoordinatesFollowEquationFour) {
  // theta in [-80, 100] deg in cells of 2 deg: k = 80, Delta = 2, 90 cells.
  const auto grid = CellGrid<2>::Covering({-80, -80}, {100, 100}, {2, 2});
  EXPECT_EQ(grid.size(), (Cell<2>{90, 90}));
  EXPECT_DOUBLE_EQ(grid.offset()[0], 80);
  EXPECT_DOUBLE_EQ(grid.ToGrid(0, -70), 5.0);  // (theta + k) / Delta
  EXPECT_DOUBLE_EQ(grid.FromGrid(1, 5.0), -70);
  EXPECT_DOUBLE_EQ(grid.CellCentre(0, 0), -79);
  EXPECT_EQ(grid.CellOf({-70.5, 99.9}), (Cell<2>{4, 89}));
  EXPECT_EQ(grid.CellOf({-81, 100}), (Cell<2>{-1, 90}));
  EXPECT_DOUBLE_EQ(grid.lower()[0], -80);
  EXPECT_DOUBLE_EQ(grid.upper()[1], 100);
  // A span that is a whole number of cells up to rounding is not given an extra cell.
  EXPECT_EQ(CellGrid<2>::Covering({0, 0}, {0.3, 1}, {0.1, 0.1}).size(), (Cell<2>{3, 10}));
}

TEST(CellGrid, FillGivesTheSameGridForAnyThreadCount) {
  const auto member = [](const Cell<3>& c) { return (c[0] * 7 + c[1] * 3 + c[2]) % 5 < 2; };
  CellGrid<3> one({33, 17, 9}, {0, 0, 0}, {1, 1, 1}), two = one;
  one.Fill(member, 1);
  two.Fill(member, 2);
  std::int64_t expected = 0, visited = 0, last = -1;
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 17; ++j)
      for (int i = 0; i < 33; ++i) {
        EXPECT_EQ(one.Contains({i, j, k}), member({i, j, k}));
        EXPECT_EQ(two.Contains({i, j, k}), member({i, j, k}));
        expected += member({i, j, k});
      }
  EXPECT_EQ(one.Count(), expected);
  one.ForEachMember([&](const Cell<3>& c) {
    EXPECT_TRUE(member(c));
    EXPECT_GT(one.LinearIndex(c), last);  // in index order
    last = one.LinearIndex(c);
    ++visited;
  });
  EXPECT_EQ(visited, expected);
}

TEST(CellGrid, ConnectedFollowsFreeFaceNeighbours) {
  // A 9 x 9 grid with a wall at x = 4; a gap at y = 8 joins the halves.
  CellGrid<2> grid({9, 9}, {0, 0}, {1, 1});
  grid.Fill([](const Cell<2>& c) { return c[0] != 4 || c[1] == 8; }, 1);
  EXPECT_TRUE(Connected<2>(grid, {0, 0}, {8, 0}));
  grid.Set({4, 8}, false);
  EXPECT_FALSE(Connected<2>(grid, {0, 0}, {8, 0}));
  EXPECT_TRUE(Connected<2>(grid, {0, 0}, {3, 8}));
  // A diagonal contact is not a connection.
  CellGrid<2> diagonal({2, 2}, {0, 0}, {1, 1});
  diagonal.Set({0, 0});
  diagonal.Set({1, 1});
  EXPECT_FALSE(Connected<2>(diagonal, {0, 0}, {1, 1}));
  EXPECT_FALSE(Connected<2>(grid, {4, 4}, {0, 0}));  // a blocked endpoint
}

}  // namespace
}  // namespace trajbench
