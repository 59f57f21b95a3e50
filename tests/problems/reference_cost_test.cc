#include "trajbench/problems/detail/reference_cost.h"

#include <gtest/gtest.h>

#include "trajbench/core/rng.h"
#include "trajbench/problems/detail/segment_cells.h"

namespace trajbench::detail {
namespace {

template <int Dim>
std::set<Cell<Dim>> Walk(const std::array<double, Dim>& from, const std::array<double, Dim>& to) {
  std::set<Cell<Dim>> cells;
  TraverseSegment<Dim>(from, to, [&](const Cell<Dim>& c) { return cells.insert(c).second; });
  return cells;
}

// The paper-style plane sweep and the voxel walk are independent ways to the same set B.
TEST(ReferenceCost, PlaneSweepFindsTheWalksCells) {
  Rng rng(14);
  for (int i = 0; i < 2000; ++i) {
    std::array<double, 3> a{}, b{};
    for (int j = 0; j < 3; ++j) {
      a[j] = rng.Uniform(-8, 8);
      b[j] = rng.Uniform(-8, 8);
    }
    ASSERT_EQ(CollectSegmentCells<3>(a, b), Walk<3>(a, b));
    const std::array<double, 2> a2{a[0], a[1]}, b2{b[0], b[1]};
    ASSERT_EQ(CollectSegmentCells<2>(a2, b2), Walk<2>(a2, b2));
  }
  // Ties in exact arithmetic: through corners, along boundaries, zero length.
  using P = std::array<double, 3>;
  for (const auto& [a, b] : {std::pair<P, P>{{0, 0, 0}, {4, 4, 4}},
                             {{1, 1, 0.5}, {1, 1, 3.5}},
                             {{0.5, 2, 2}, {3.5, 2, 2}},
                             {{1, 1, 1}, {1, 1, 1}},
                             {{0, 0, 0}, {2, 4, 8}},
                             {{0.5, 0.5, 1}, {2.5, 2.5, 1}}})
    EXPECT_EQ(CollectSegmentCells<3>(a, b), Walk<3>(a, b));
}

// Segments through a cell corner at a random parameter: in floating point the segment passes
// the corner within rounding, on one side or the other, and the crossing times say which. The
// sweep places each crossing point by those times (not by its rounded coordinates, which put it
// on the corner in about 1 case of 10^4 here: a cell too many), so it still finds the walk's set.
TEST(ReferenceCost, PlaneSweepPlacesCrossingsByTheirTimes) {
  Rng rng(15);
  for (int i = 0; i < 20000; ++i) {
    const double t = rng.Uniform(0, 1);
    const std::array<double, 3> corner{3, 4, -2};
    std::array<double, 3> a{}, b{};
    for (int j = 0; j < 3; ++j) {
      const double run = rng.Uniform(-9, 9);
      a[j] = corner[j] - t * run;
      b[j] = a[j] + run;
    }
    ASSERT_EQ(CollectSegmentCells<3>(a, b), Walk<3>(a, b)) << i;
    const std::array<double, 2> a2{a[0], a[1]}, b2{b[0], b[1]};
    ASSERT_EQ(CollectSegmentCells<2>(a2, b2), Walk<2>(a2, b2)) << i;
  }
  // One that the coordinates' rounding put on the corner (3, 4): 7 cells by it, the walk's 6.
  const std::array<double, 2> from{1.4691577030107217, 3.5933050277455738};
  const std::array<double, 2> to{5.7946246292923638, 4.7424408041944464};
  EXPECT_EQ(CollectSegmentCells<2>(from, to).size(), 6u);
  EXPECT_EQ(CollectSegmentCells<2>(from, to), Walk<2>(from, to));
}

}  // namespace
}  // namespace trajbench::detail
