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

}  // namespace
}  // namespace trajbench::detail
