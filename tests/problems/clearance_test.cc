#include "trajbench/problems/clearance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "trajbench/core/rng.h"
#include "trajbench/problems/detail/segment_cells.h"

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

// The largest r <= 254 such that every cell of the block ahead of `cell` in `orthant` (index
// cell[a] .. cell[a] + r on each axis, mirrored where the orthant's bit is set) is a member, or
// -1: by testing blocks of growing size.
template <int Dim>
int BruteForceOrthantRadius(const CellGrid<Dim>& grid, unsigned orthant, const Cell<Dim>& cell) {
  if (!grid.Contains(cell)) return -1;
  for (int r = 1; r <= 254; ++r) {
    Cell<Dim> offset{};
    while (true) {
      Cell<Dim> n;
      for (int axis = 0; axis < Dim; ++axis)
        n[axis] = cell[axis] + ((orthant >> axis) & 1u ? -offset[axis] : offset[axis]);
      if (!grid.Contains(n)) return r - 1;
      int axis = 0;
      while (axis < Dim && ++offset[axis] > r) offset[axis++] = 0;
      if (axis == Dim) break;
    }
  }
  return 254;
}

// A grid of unit cells, each one blocked with probability `blocked_share` (draws of `rng`).
template <int Dim>
CellGrid<Dim> RandomGrid(const Cell<Dim>& size, double blocked_share, Rng& rng) {
  typename CellGrid<Dim>::Point ones;
  ones.fill(1.0);
  CellGrid<Dim> grid(size, {}, ones);
  for (std::int64_t i = 0; i < grid.cell_count(); ++i)
    grid.Set(grid.CellAt(i), !rng.Bernoulli(blocked_share));
  return grid;
}

// Both clearances of every cell against brute force: the ball's radius, and the radius of the
// block ahead in each orthant, never below the ball's (the block lies in the ball) and often
// above it.
template <int Dim>
void ExpectRadiiMatchBruteForce(const Cell<Dim>& size, double blocked_share, std::uint64_t seed) {
  Rng rng(seed);
  const CellGrid<Dim> grid = RandomGrid<Dim>(size, blocked_share, rng);
  const ClearanceGrid<Dim> clearance(grid);
  const OrthantClearance<Dim> ahead(grid);
  std::int64_t larger = 0;
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) {
    const Cell<Dim> cell = grid.CellAt(i);
    const int radius = clearance.Radius(cell);
    ASSERT_EQ(radius, BruteForceRadius<Dim>(grid, cell)) << ::testing::PrintToString(cell);
    for (unsigned orthant = 0; orthant < (1u << Dim); ++orthant) {
      const int radius_ahead = ahead.Radius(orthant, cell);
      ASSERT_EQ(radius_ahead, BruteForceOrthantRadius<Dim>(grid, orthant, cell))
          << ::testing::PrintToString(cell) << " orthant " << orthant;
      ASSERT_GE(radius_ahead, radius);
      larger += radius_ahead > radius;
    }
  }
  EXPECT_GT(larger, grid.cell_count() / 4);
  for (const int beyond : {-1, size[Dim - 1]}) {
    Cell<Dim> outside{};
    outside[Dim - 1] = beyond;
    EXPECT_EQ(clearance.Radius(outside), -1);
    EXPECT_EQ(ahead.Radius(0, outside), -1);
    EXPECT_EQ(ahead.Radius((1u << Dim) - 1, outside), -1);
  }
}

// A grid of unit cells, every one a member.
CellGrid<2> FullGrid(const Cell<2>& size) {
  CellGrid<2> grid(size, {0, 0}, {1, 1});
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) grid.Set(grid.CellAt(i));
  return grid;
}

TEST(ClearanceGrid, FullGridRadiusIsTheDistanceToTheBorder) {
  const CellGrid<2> grid = FullGrid({5, 7});
  const ClearanceGrid<2> clearance(grid);
  EXPECT_EQ(clearance.Radius({0, 0}), 0);
  EXPECT_EQ(clearance.Radius({1, 3}), 1);
  EXPECT_EQ(clearance.Radius({2, 3}), 2);
  EXPECT_EQ(clearance.Radius({2, 5}), 1);
  EXPECT_EQ(clearance.Radius({5, 0}), -1);
}

TEST(ClearanceGrid, RandomGridsMatchBruteForceAroundAndAhead) {
  ExpectRadiiMatchBruteForce<2>({31, 23}, 0.02, 1);
  ExpectRadiiMatchBruteForce<2>({40, 40}, 0.002, 2);
  ExpectRadiiMatchBruteForce<2>({17, 9}, 0.3, 3);
  ExpectRadiiMatchBruteForce<3>({13, 11, 9}, 0.01, 4);
  ExpectRadiiMatchBruteForce<3>({12, 12, 12}, 0.0005, 5);
}

TEST(ClearanceGrid, RadiusIsCappedAt254) {
  const CellGrid<2> grid = FullGrid({600, 600});
  const ClearanceGrid<2> clearance(grid);
  EXPECT_EQ(clearance.Radius({300, 300}), 254);
  EXPECT_EQ(clearance.Radius({3, 300}), 3);
  const OrthantClearance<2> ahead(grid);
  EXPECT_EQ(ahead.Radius(0, {300, 300}), 254);
  EXPECT_EQ(ahead.Radius(0, {3, 500}), 99);  // 600 - 1 - 500 cells ahead on axis 1
  EXPECT_EQ(ahead.Radius(3, {3, 500}), 3);   // 3 cells behind on axis 0
}

// BoxInside against testing every cell of the box, on random boxes (in, around and beyond the
// grid, empty ones included) of random grids. The 400 x 400 grid has over 2^16 cells outside,
// so its prefix counts wrap modulo 2^16: a box's count must come out exact anyway.
template <int Dim>
void ExpectBoxesMatchBruteForce(const Cell<Dim>& size, double blocked_share, int max_side,
                                std::uint64_t seed) {
  Rng rng(seed);
  const CellGrid<Dim> grid = RandomGrid<Dim>(size, blocked_share, rng);
  const ClearanceGrid<Dim> clearance(grid);
  int inside = 0, outside = 0;
  for (int i = 0; i < 20000; ++i) {
    Cell<Dim> lower, upper;
    for (int axis = 0; axis < Dim; ++axis) {
      lower[axis] = static_cast<int>(rng.UniformInt(-2, size[axis] + 1));
      upper[axis] = lower[axis] + static_cast<int>(rng.UniformInt(-1, max_side));
    }
    bool expected = true;
    Cell<Dim> cell = lower;
    for (int axis = 0; axis < Dim; ++axis) expected = expected && lower[axis] <= upper[axis];
    while (expected) {
      expected = grid.Contains(cell);
      int axis = 0;
      while (axis < Dim && ++cell[axis] > upper[axis]) cell[axis] = lower[axis], ++axis;
      if (axis == Dim) break;
    }
    ASSERT_EQ(clearance.BoxInside(lower, upper), expected)
        << ::testing::PrintToString(lower) << " .. " << ::testing::PrintToString(upper);
    (expected ? inside : outside) += 1;
  }
  // Both answers are well represented.
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST(ClearanceGrid, BoxInsideMatchesBruteForce) {
  ExpectBoxesMatchBruteForce<2>({31, 23}, 0.01, 8, 6);
  ExpectBoxesMatchBruteForce<2>({400, 400}, 0.45, 1, 7);
  ExpectBoxesMatchBruteForce<3>({13, 11, 9}, 0.005, 5, 8);
}

TEST(ClearanceGrid, BoxInsideLeavesBoxesOf65536CellsOrMoreUncounted) {
  CellGrid<2> grid({300, 300}, {0, 0}, {1, 1});
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) grid.Set(grid.CellAt(i));
  const ClearanceGrid<2> clearance(grid);
  EXPECT_TRUE(clearance.BoxInside({0, 0}, {255, 254}));   // 65280 cells
  EXPECT_FALSE(clearance.BoxInside({0, 0}, {255, 255}));  // 65536: not counted
  EXPECT_FALSE(clearance.BoxInside({0, 0}, {299, 300}));  // beyond the grid
  EXPECT_FALSE(clearance.BoxInside({5, 5}, {4, 9}));      // empty
}

// The walk with the promises of the block ahead in the segment's orthant (what WalkInside
// gives a segment that moves on every axis) returns the verdict of the walk over every cell, on
// random segments over random grids, many through corners (ends on a quarter-cell lattice).
template <int Dim>
void ExpectOrthantWalksMatchTheWalkOverEveryCell(const Cell<Dim>& size, double blocked_share,
                                                 std::uint64_t seed) {
  Rng rng(seed);
  const CellGrid<Dim> grid = RandomGrid<Dim>(size, blocked_share, rng);
  const OrthantClearance<Dim> ahead(grid);
  int inside = 0, probes = 0, cells = 0;
  for (int i = 0; i < 20000; ++i) {
    std::array<double, Dim> from{}, to{};
    unsigned orthant = 0;
    bool moves = true;
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = rng.Uniform(-1.0, size[axis] + 1.0);
      to[axis] = rng.Uniform(-1.0, size[axis] + 1.0);
      if (i % 2 == 1) {
        from[axis] = std::round(from[axis] * 4.0) / 4.0;
        to[axis] = std::round(to[axis] * 4.0) / 4.0;
      }
      moves = moves && to[axis] != from[axis];
      if (to[axis] < from[axis]) orthant |= 1u << axis;
    }
    if (!moves) continue;
    const bool expected = TraverseSegment<Dim>(from, to, [&](const Cell<Dim>& cell) {
      ++cells;
      return grid.Contains(cell);
    });
    const bool walked = WalkSegment<Dim>(from, to, [&](const Cell<Dim>& cell) {
      ++probes;
      return ahead.Radius(orthant, cell);
    });
    ASSERT_EQ(walked, expected) << ::testing::PrintToString(from) << " -> "
                                << ::testing::PrintToString(to);
    inside += expected;
  }
  EXPECT_GT(inside, 1000);  // both verdicts well represented
  EXPECT_LT(inside, 19000);
  EXPECT_LT(probes, cells);  // and the promises were used
}

// A ClearanceGrid's free runs (2D): the first cell outside in a range along either axis is the
// one a scan of the cells finds, also in ranges longer than the table's saturation (a grid wider
// than 65535 cells).
TEST(ClearanceGrid, FreeRunsFindTheFirstCellOutside) {
  Rng rng(5);
  auto grid = CellGrid<2>::Covering({0, 0}, {70000, 3}, {1, 1});
  grid.Fill([](const Cell<2>& c) { return !(c[1] == 1 && (c[0] == 3 || c[0] == 69990)); }, 1);
  const ClearanceGrid<2> clearance(grid);
  for (int i = 0; i < 2000; ++i) {
    const int axis = static_cast<int>(rng.UniformInt(2));
    const int line = static_cast<int>(rng.UniformInt(grid.size()[1 - axis]));
    const int extent = grid.size()[axis];
    int low = static_cast<int>(rng.UniformInt(extent));
    const int high =
        i % 4 == 0 ? extent - 1 : std::min(extent - 1, low + static_cast<int>(rng.UniformInt(8)));
    if (i % 8 == 0) low = 0;
    int expected = high + 1;
    for (int c = high; c >= low; --c) {
      Cell<2> cell;
      cell[axis] = c;
      cell[1 - axis] = line;
      if (!grid.Contains(cell)) expected = c;
    }
    EXPECT_EQ(clearance.Runs(axis).FirstOutside(line, low, high), expected)
        << axis << " " << line << " " << low << " " << high;
    EXPECT_EQ(clearance.Runs(axis).RangeInside(line, low, high), expected > high);
  }
}

TEST(OrthantClearance, WalksMatchTheWalkOverEveryCell) {
  ExpectOrthantWalksMatchTheWalkOverEveryCell<2>({60, 50}, 0.002, 46);
  ExpectOrthantWalksMatchTheWalkOverEveryCell<2>({40, 40}, 0.0005, 47);
  ExpectOrthantWalksMatchTheWalkOverEveryCell<3>({20, 18, 16}, 0.0002, 48);
}

// A grid of unit cells, every one a member except those of up to `boxes` random boxes of 3 to
// max_side cells a side, apart from each other (as the maze's obstacles): a box that would touch
// one already placed is drawn again, at most 100 times per box.
template <int Dim>
CellGrid<Dim> BoxesGrid(const Cell<Dim>& size, int boxes, int max_side, Rng& rng) {
  typename CellGrid<Dim>::Point ones;
  ones.fill(1.0);
  CellGrid<Dim> grid(size, {}, ones);
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) grid.Set(grid.CellAt(i));
  const auto in = [](const Cell<Dim>& cell, const Cell<Dim>& lower, const Cell<Dim>& upper) {
    for (int axis = 0; axis < Dim; ++axis)
      if (cell[axis] < lower[axis] || cell[axis] > upper[axis]) return false;
    return true;
  };
  for (int placed = 0, tries = 0; placed < boxes && tries < 100 * boxes; ++tries) {
    Cell<Dim> lower{}, upper{}, around_lower{}, around_upper{};
    for (int axis = 0; axis < Dim; ++axis) {
      const int side = static_cast<int>(rng.UniformInt(3, max_side));
      lower[axis] = static_cast<int>(rng.UniformInt(0, size[axis] - side));
      upper[axis] = lower[axis] + side - 1;
      around_lower[axis] = lower[axis] - 1;
      around_upper[axis] = upper[axis] + 1;
    }
    bool apart = true;
    for (std::int64_t i = 0; i < grid.cell_count() && apart; ++i) {
      const Cell<Dim> cell = grid.CellAt(i);
      apart = grid.Contains(cell) || !in(cell, around_lower, around_upper);
    }
    if (!apart) continue;
    for (std::int64_t i = 0; i < grid.cell_count(); ++i) {
      const Cell<Dim> cell = grid.CellAt(i);
      if (in(cell, lower, upper)) grid.Set(cell, false);
    }
    ++placed;
  }
  return grid;
}

TEST(OutsideBoxes, KeepsOnlyFewBoxes) {
  const CellGrid<2> full = FullGrid({30, 20});
  const OutsideBoxes<2> none(full);
  EXPECT_TRUE(none.kept());
  EXPECT_EQ(none.box_count(), 0);
  Rng rng(51);
  const OutsideBoxes<2> maze(BoxesGrid<2>({80, 60}, 12, 20, rng));
  EXPECT_TRUE(maze.kept());
  EXPECT_GE(maze.box_count(), 1);
  EXPECT_LE(maze.box_count(), OutsideBoxes<2>::kMostBoxes);
  const OutsideBoxes<2> scattered(RandomGrid<2>({40, 40}, 0.2, rng));  // ~320 single cells
  EXPECT_FALSE(scattered.kept());
  // A disc's outside: most of the cover's boxes are thin steps along the curve.
  CellGrid<2> disc({60, 60}, {0, 0}, {1, 1});
  for (std::int64_t i = 0; i < disc.cell_count(); ++i) {
    const Cell<2> cell = disc.CellAt(i);
    const double x = cell[0] - 29.5, y = cell[1] - 29.5;
    disc.Set(cell, x * x + y * y < 27.0 * 27.0);
  }
  EXPECT_FALSE(OutsideBoxes<2>(disc).kept());
}

// The verdict of AnyOverlap with SegmentMeetsBox (WalkInside's) against the walk over every cell,
// on random segments whose span box lies in the grid, over grids of random boxes, many through
// corners (ends on a quarter-cell lattice, flat pieces among them). Only a cover of exactly the
// outside cells passes: a box left out or one cell too many shows as a wrong verdict somewhere.
template <int Dim>
void ExpectBoxVerdictsMatchTheWalkOverEveryCell(const Cell<Dim>& size, int boxes, int max_side,
                                                std::uint64_t seed) {
  Rng rng(seed);
  const CellGrid<Dim> grid = BoxesGrid<Dim>(size, boxes, max_side, rng);
  const OutsideBoxes<Dim> outside(grid);
  ASSERT_TRUE(outside.kept());
  if (boxes > 64) {
    EXPECT_GT(outside.box_count(), 64);  // masks of two words or more
  }
  int inside = 0, tested = 0;
  for (int i = 0; i < 40000; ++i) {
    std::array<double, Dim> from{}, to{}, delta{};
    Cell<Dim> lower{}, upper{};
    bool in_grid = true;
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = rng.Uniform(0.0, size[axis]);
      to[axis] = rng.Uniform(0.0, size[axis]);
      if (i % 2 == 1) {
        from[axis] = std::round(from[axis] * 4.0) / 4.0;
        to[axis] = std::round(to[axis] * 4.0) / 4.0;
        if (rng.Bernoulli(0.2)) to[axis] = from[axis];
      }
      if (i % 4 == 0) to[axis] = from[axis] + (to[axis] - from[axis]) / 8.0;  // short ones
      delta[axis] = to[axis] - from[axis];
      lower[axis] = static_cast<int>(std::ceil(std::min(from[axis], to[axis]))) - 1;
      upper[axis] = static_cast<int>(std::floor(std::max(from[axis], to[axis])));
      in_grid = in_grid && lower[axis] >= 0 && upper[axis] < size[axis];
    }
    if (!in_grid) continue;
    const bool expected =
        TraverseSegment<Dim>(from, to, [&](const Cell<Dim>& cell) { return grid.Contains(cell); });
    const bool meets =
        outside.AnyOverlap(lower, upper, [&](const Cell<Dim>& low, const Cell<Dim>& high) {
          return SegmentMeetsBox<Dim>(from, delta, low, high);
        });
    ASSERT_EQ(!meets, expected) << ::testing::PrintToString(from) << " -> "
                                << ::testing::PrintToString(to);
    inside += expected;
    ++tested;
  }
  EXPECT_GT(inside, tested / 20);  // both verdicts well represented
  EXPECT_LT(inside, tested - tested / 20);
}

TEST(OutsideBoxes, VerdictsMatchTheWalkOverEveryCell) {
  ExpectBoxVerdictsMatchTheWalkOverEveryCell<2>({60, 50}, 10, 15, 52);
  ExpectBoxVerdictsMatchTheWalkOverEveryCell<2>({40, 40}, 30, 10, 53);
  ExpectBoxVerdictsMatchTheWalkOverEveryCell<3>({20, 18, 16}, 8, 5, 54);
  ExpectBoxVerdictsMatchTheWalkOverEveryCell<2>({120, 120}, 150, 6, 55);
}

}  // namespace
}  // namespace trajbench
