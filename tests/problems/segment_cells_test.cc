#include "trajbench/problems/detail/segment_cells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

template <int Dim>
using Point = std::array<double, Dim>;

// The reference: does the closed segment meet the closed cell? The slab test, with the
// crossing times computed by the same expression, (boundary - from) / delta, as the walk, within
// the segment's span on each axis (the far end's rule).
template <int Dim>
bool SegmentMeetsCell(const Point<Dim>& from, const Point<Dim>& to, const Cell<Dim>& cell) {
  double enter = 0.0, exit = 1.0;
  for (int axis = 0; axis < Dim; ++axis) {
    const double low = cell[axis], high = cell[axis] + 1.0;
    if (high < std::min(from[axis], to[axis]) || low > std::max(from[axis], to[axis])) return false;
    const double delta = to[axis] - from[axis];
    if (delta == 0.0) {
      if (from[axis] < low || from[axis] > high) return false;
      continue;
    }
    double t0 = (low - from[axis]) / delta, t1 = (high - from[axis]) / delta;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    exit = std::min(exit, t1);
  }
  return enter <= exit;
}

// Every cell of the bounding box (grown by one cell) tested against the segment.
template <int Dim>
std::set<Cell<Dim>> BruteForceCells(const Point<Dim>& from, const Point<Dim>& to) {
  Cell<Dim> low{}, high{};
  for (int axis = 0; axis < Dim; ++axis) {
    low[axis] = static_cast<int>(std::floor(std::min(from[axis], to[axis]))) - 1;
    high[axis] = static_cast<int>(std::floor(std::max(from[axis], to[axis]))) + 1;
  }
  std::set<Cell<Dim>> cells;
  Cell<Dim> cell = low;
  while (true) {
    if (SegmentMeetsCell<Dim>(from, to, cell)) cells.insert(cell);
    int axis = 0;  // odometer step: the next cell of the box, axis 0 fastest
    while (axis < Dim && ++cell[axis] > high[axis]) {
      cell[axis] = low[axis];
      ++axis;
    }
    if (axis == Dim) break;
  }
  return cells;
}

template <int Dim>
std::vector<Cell<Dim>> WalkCells(const Point<Dim>& from, const Point<Dim>& to) {
  std::vector<Cell<Dim>> cells;
  const bool finished = TraverseSegment<Dim>(from, to, [&](const Cell<Dim>& cell) {
    cells.push_back(cell);
    return true;
  });
  EXPECT_TRUE(finished);
  return cells;
}

// The walk gives the brute-force set, each cell once.
template <int Dim>
void ExpectSameAsBruteForce(const Point<Dim>& from, const Point<Dim>& to) {
  const std::vector<Cell<Dim>> walked = WalkCells<Dim>(from, to);
  const std::set<Cell<Dim>> walked_set(walked.begin(), walked.end());
  const std::set<Cell<Dim>> expected = BruteForceCells<Dim>(from, to);
  EXPECT_EQ(walked.size(), walked_set.size()) << "a cell was visited twice";
  EXPECT_EQ(walked_set, expected) << ::testing::PrintToString(from) << " -> "
                                  << ::testing::PrintToString(to);
}

TEST(SegmentCells, HandCountedCases2d) {
  using P = Point<2>;
  // Inside one cell.
  EXPECT_EQ(WalkCells<2>(P{0.2, 0.3}, P{0.7, 0.9}).size(), 1u);
  // A generic diagonal: (0.5, 0.2) -> (2.5, 1.2) crosses x = 1, x = 2 and y = 1 (at x = 2.1).
  EXPECT_EQ(WalkCells<2>(P{0.5, 0.2}, P{2.5, 1.2}),
            (std::vector<Cell<2>>{{0, 0}, {1, 0}, {2, 0}, {2, 1}}));
  // Through the corners (1, 1) and (2, 2): the three cells on the diagonal plus the four that
  // touch it only at a corner.
  const auto diagonal = WalkCells<2>(P{0.5, 0.5}, P{2.5, 2.5});
  EXPECT_EQ(std::set<Cell<2>>(diagonal.begin(), diagonal.end()),
            (std::set<Cell<2>>{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 0}, {1, 2}, {2, 1}}));
  // Along the boundary y = 1: both rows.
  EXPECT_EQ(WalkCells<2>(P{0.5, 1.0}, P{2.5, 1.0}).size(), 6u);
  // A zero-length segment on a corner touches the four cells around it.
  EXPECT_EQ(WalkCells<2>(P{3.0, -2.0}, P{3.0, -2.0}).size(), 4u);
  // An endpoint on a boundary adds the cell beyond it; a start on one, the cell behind.
  EXPECT_EQ(WalkCells<2>(P{0.5, 0.5}, P{1.0, 0.5}), (std::vector<Cell<2>>{{0, 0}, {1, 0}}));
  EXPECT_EQ(WalkCells<2>(P{1.0, 0.5}, P{0.5, 0.5}), (std::vector<Cell<2>>{{1, 0}, {0, 0}}));
  // Negative direction, negative cells.
  EXPECT_EQ(WalkCells<2>(P{-0.5, -0.5}, P{-2.5, -0.5}),
            (std::vector<Cell<2>>{{-1, -1}, {-2, -1}, {-3, -1}}));
}

TEST(SegmentCells, HandCountedCases3d) {
  using P = Point<3>;
  // Zero length on a grid vertex: the eight cells around it.
  EXPECT_EQ(WalkCells<3>(P{1, 1, 1}, P{1, 1, 1}).size(), 8u);
  // The main diagonal of cell (0,0,0) through the vertex (1,1,1) into (1,1,1): every cell
  // around that vertex is touched, so 8.
  EXPECT_EQ(WalkCells<3>(P{0.5, 0.5, 0.5}, P{1.5, 1.5, 1.5}).size(), 8u);
  // Along an edge line x = 1, y = 1: four columns of cells, three layers in z.
  EXPECT_EQ(WalkCells<3>(P{1, 1, 0.5}, P{1, 1, 2.5}).size(), 12u);
  // In a face plane z = 2, diagonal in x and y through the edge x = 1, y = 1.
  EXPECT_EQ(WalkCells<3>(P{0.5, 0.5, 2}, P{1.5, 1.5, 2}).size(), 8u);
  // Axis-aligned inside a row of cells.
  EXPECT_EQ(WalkCells<3>(P{0.5, 0.5, 0.5}, P{4.5, 0.5, 0.5}).size(), 5u);
}

TEST(SegmentCells, HardCasesMatchBruteForce) {
  using P2 = Point<2>;
  using P3 = Point<3>;
  const std::vector<std::pair<P2, P2>> cases2 = {
      {{0.5, 0.5}, {3.5, 0.5}},   {{0.5, 2.0}, {4.5, 2.0}},     {{2.0, 0.5}, {2.0, -3.5}},
      {{1.0, 1.0}, {3.0, 3.0}},   {{0.0, 0.0}, {4.0, 2.0}},     {{3.0, 1.0}, {1.0, 2.0}},
      {{1.0, 1.0}, {1.0, 1.0}},   {{0.5, 1.0}, {0.5, 1.0}},     {{1.5, 1.5}, {1.5, 1.5}},
      {{-1.0, -1.0}, {2.0, 5.0}}, {{0.25, 0.75}, {1.75, 0.25}}, {{2.0, 2.0}, {0.0, 3.0}},
      {{-3.5, 2.0}, {4.0, 2.0}},  {{5.0, 5.0}, {-5.0, -5.0}},   {{0.1, 0.0}, {0.9, 0.0}},
  };
  for (const auto& [from, to] : cases2) ExpectSameAsBruteForce<2>(from, to);
  const std::vector<std::pair<P3, P3>> cases3 = {
      {{0.5, 0.5, 0.5}, {3.5, 0.5, 0.5}},
      {{1, 1, 0.5}, {1, 1, 3.5}},
      {{0, 0, 0}, {3, 3, 3}},
      {{0, 0, 0}, {2, 4, 6}},
      {{1, 1, 1}, {1, 1, 1}},
      {{0.5, 1, 1}, {0.5, 1, 1}},
      {{2, 0.5, 1}, {0, 2.5, 1}},
      {{-1.5, 2, -0.5}, {3, 2, 4}},
      {{3, 3, 3}, {-2, -2, -2}},
      {{0.5, 0.5, 0.5}, {1, 1, 1}},
      {{1, 0.25, 0.75}, {1, 2.75, 0.75}},
      {{4, 1.5, 2}, {1.5, 4, 2}},
  };
  for (const auto& [from, to] : cases3) ExpectSameAsBruteForce<3>(from, to);
}

// Random segments: real-valued endpoints (no ties), and endpoints on a grid of quarters, where
// ties (corners, edges, boundaries, axis-aligned and zero-length segments) are frequent and
// exact in floating point.
template <int Dim>
void RandomSegmentsMatchBruteForce(std::uint64_t seed, int count) {
  Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    const bool snapped = i % 2 == 1;
    Point<Dim> from{}, to{};
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = rng.Uniform(-6.0, 6.0);
      to[axis] = rng.Uniform(-6.0, 6.0);
      if (snapped) {
        from[axis] = std::round(from[axis] * 4.0) / 4.0;
        to[axis] = std::round(to[axis] * 4.0) / 4.0;
        if (rng.Bernoulli(0.2)) to[axis] = from[axis];  // axis-aligned pieces
      }
    }
    ExpectSameAsBruteForce<Dim>(from, to);
    if (::testing::Test::HasFailure()) return;  // one report is enough
  }
}

TEST(SegmentCells, RandomSegments2dMatchBruteForce) { RandomSegmentsMatchBruteForce<2>(11, 4000); }
TEST(SegmentCells, RandomSegments3dMatchBruteForce) { RandomSegmentsMatchBruteForce<3>(12, 4000); }

// The far end a few ulps short of a boundary, where the crossing time of that boundary can
// round to exactly 1: the walk keeps within the segment's span (no cell beyond the far end's),
// as the brute force does. Counts the cases where the time did round to 1, so that the rule is
// exercised (without it the walk takes the cell beyond: checked to fail).
template <int Dim>
void FarEndShortOfABoundaryMatchesBruteForce(std::uint64_t seed, int count) {
  Rng rng(seed);
  int rounded_to_one = 0;
  for (int i = 0; i < count; ++i) {
    Point<Dim> from{}, to{};
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = rng.Uniform(-6.0, 6.0);
      const double boundary = static_cast<double>(rng.UniformInt(-5, 5));
      const int ulps = static_cast<int>(rng.UniformInt(1, 4));
      // short of the boundary as seen from `from`
      to[axis] = boundary;
      for (int k = 0; k < ulps; ++k) to[axis] = std::nextafter(to[axis], from[axis]);
      if (from[axis] != to[axis] && (boundary - from[axis]) / (to[axis] - from[axis]) == 1.0)
        ++rounded_to_one;
    }
    ExpectSameAsBruteForce<Dim>(from, to);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(rounded_to_one, count / 100);
}

TEST(SegmentCells, FarEndShortOfABoundary2dMatchesBruteForce) {
  FarEndShortOfABoundaryMatchesBruteForce<2>(13, 4000);
  // (9 - from) / (to - from) rounds to 1 here: without the rule the walk took cell 9 on x.
  const Point<2> from{0.8730263032964585, 0.5}, to{8.999999999999998, 0.5};
  ASSERT_EQ((9.0 - from[0]) / (to[0] - from[0]), 1.0);
  const std::vector<Cell<2>> cells = WalkCells<2>(from, to);
  EXPECT_EQ(cells.size(), 9u);
  EXPECT_EQ(cells.back(), (Cell<2>{8, 0}));
}
TEST(SegmentCells, FarEndShortOfABoundary3dMatchesBruteForce) {
  FarEndShortOfABoundaryMatchesBruteForce<3>(14, 3000);
}

// SegmentMeetsBox against the brute-force set: on random segments (real ends, ends on a
// quarter-cell lattice with axis-aligned pieces, far ends an ulp short of a boundary), every
// box of cells within the segment's span box meets B exactly when one of its cells is in B.
template <int Dim>
void SegmentMeetsBoxMatchesBruteForce(std::uint64_t seed, int count) {
  Rng rng(seed);
  int met = 0, missed = 0;
  for (int i = 0; i < count; ++i) {
    Point<Dim> from{}, to{}, delta{};
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = rng.Uniform(-6.0, 6.0);
      to[axis] = rng.Uniform(-6.0, 6.0);
      if (i % 3 == 1) {
        from[axis] = std::round(from[axis] * 4.0) / 4.0;
        to[axis] = std::round(to[axis] * 4.0) / 4.0;
        if (rng.Bernoulli(0.2)) to[axis] = from[axis];
      } else if (i % 3 == 2) {
        to[axis] = std::nextafter(std::round(to[axis]), from[axis]);
      }
      delta[axis] = to[axis] - from[axis];
    }
    const std::set<Cell<Dim>> cells = BruteForceCells<Dim>(from, to);
    Cell<Dim> span_lower{}, span_upper{};  // the span box: ceil(min) - 1 .. floor(max)
    for (int axis = 0; axis < Dim; ++axis) {
      span_lower[axis] = static_cast<int>(std::ceil(std::min(from[axis], to[axis]))) - 1;
      span_upper[axis] = static_cast<int>(std::floor(std::max(from[axis], to[axis])));
    }
    ASSERT_TRUE(SegmentMeetsBox<Dim>(from, delta, span_lower, span_upper));
    for (int box = 0; box < 8; ++box) {
      Cell<Dim> lower{}, upper{};
      for (int axis = 0; axis < Dim; ++axis) {
        const int a = static_cast<int>(rng.UniformInt(span_lower[axis], span_upper[axis]));
        const int b = static_cast<int>(rng.UniformInt(span_lower[axis], span_upper[axis]));
        lower[axis] = std::min(a, b);
        upper[axis] = std::max(a, b);
      }
      const bool expected = std::any_of(cells.begin(), cells.end(), [&](const Cell<Dim>& cell) {
        for (int axis = 0; axis < Dim; ++axis)
          if (cell[axis] < lower[axis] || cell[axis] > upper[axis]) return false;
        return true;
      });
      ASSERT_EQ(SegmentMeetsBox<Dim>(from, delta, lower, upper), expected)
          << ::testing::PrintToString(from) << " -> " << ::testing::PrintToString(to) << " box "
          << ::testing::PrintToString(lower) << " .. " << ::testing::PrintToString(upper);
      (expected ? met : missed) += 1;
    }
  }
  EXPECT_GT(met, count / 2);  // both answers well represented
  EXPECT_GT(missed, count / 2);
}

TEST(SegmentCells, SegmentMeetsBox2dMatchesBruteForce) {
  SegmentMeetsBoxMatchesBruteForce<2>(15, 4000);
}
TEST(SegmentCells, SegmentMeetsBox3dMatchesBruteForce) {
  SegmentMeetsBoxMatchesBruteForce<3>(16, 2000);
}

TEST(SegmentCells, StopsAtTheFirstRefusedCell) {
  int visits = 0;
  const bool finished =
      TraverseSegment<2>(Point<2>{0.5, 0.5}, Point<2>{9.5, 0.5}, [&](const Cell<2>& cell) {
        ++visits;
        return cell[0] < 3;
      });
  EXPECT_FALSE(finished);
  EXPECT_EQ(visits, 4);  // cells 0, 1, 2 accepted, cell 3 refused, 4..9 never visited
}

TEST(SegmentCells, CellsComeInOrderAlongTheSegment) {
  // Consecutive cells of a generic segment share a face.
  Rng rng(5);
  for (int i = 0; i < 200; ++i) {
    Point<3> from{}, to{};
    for (int axis = 0; axis < 3; ++axis) {
      from[axis] = rng.Uniform(-5, 5);
      to[axis] = rng.Uniform(-5, 5);
    }
    const auto cells = WalkCells<3>(from, to);
    for (std::size_t k = 1; k < cells.size(); ++k) {
      int distance = 0;
      for (int axis = 0; axis < 3; ++axis)
        distance += std::abs(cells[k][axis] - cells[k - 1][axis]);
      ASSERT_EQ(distance, 1);
    }
    EXPECT_EQ(cells.front(),
              (Cell<3>{static_cast<int>(std::floor(from[0])), static_cast<int>(std::floor(from[1])),
                       static_cast<int>(std::floor(from[2]))}));
  }
}

// WalkSegment with arbitrary promises: every cell it probes is in B, and every cell of B is
// probed or lies within the promise of a probed cell, the block ahead of it (index + k * step,
// 0 <= k <= r, on a moving axis; within r on a still one). Promises are drawn at random per probe
// (large ones make the walk jump often, also past the far end), on the same random and
// snapped segments as above.
template <int Dim>
void JumpsCoverEveryCell(std::uint64_t seed, int count) {
  Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    const bool snapped = i % 2 == 1;
    Point<Dim> from{}, to{};
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = rng.Uniform(-12.0, 12.0);
      to[axis] = rng.Uniform(-12.0, 12.0);
      if (snapped) {
        from[axis] = std::round(from[axis] * 4.0) / 4.0;
        to[axis] = std::round(to[axis] * 4.0) / 4.0;
        if (rng.Bernoulli(0.2)) to[axis] = from[axis];
      }
    }
    const std::set<Cell<Dim>> expected = BruteForceCells<Dim>(from, to);
    std::vector<std::pair<Cell<Dim>, int>> probed;
    const int largest = 1 + static_cast<int>(rng.UniformInt(std::uint64_t{8}));
    const bool finished = WalkSegment<Dim>(from, to, [&](const Cell<Dim>& cell) {
      const int radius = static_cast<int>(rng.UniformInt(std::uint64_t(largest + 1)));
      probed.emplace_back(cell, radius);
      return radius;
    });
    ASSERT_TRUE(finished);
    for (const auto& [cell, radius] : probed) {
      ASSERT_TRUE(expected.count(cell)) << "probed a cell outside B";
    }
    for (const Cell<Dim>& cell : expected) {
      const bool covered = std::any_of(probed.begin(), probed.end(), [&](const auto& probe) {
        for (int axis = 0; axis < Dim; ++axis) {
          const int offset = cell[axis] - probe.first[axis];
          const int ahead = to[axis] > from[axis] ? offset : to[axis] < from[axis] ? -offset : 0;
          if (std::abs(offset) > probe.second || ahead < 0) return false;
        }
        return true;
      });
      ASSERT_TRUE(covered) << ::testing::PrintToString(cell) << " of "
                           << ::testing::PrintToString(from) << " -> "
                           << ::testing::PrintToString(to) << " neither probed nor promised";
    }
  }
}

TEST(SegmentCells, Jumps2dCoverEveryCell) { JumpsCoverEveryCell<2>(21, 4000); }
TEST(SegmentCells, Jumps3dCoverEveryCell) { JumpsCoverEveryCell<3>(22, 3000); }

TEST(SegmentCells, JumpsSkipProbes) {
  // A promise of 4 everywhere: along 101 cells the walk probes one cell in five.
  int probes = 0;
  EXPECT_TRUE(WalkSegment<2>(Point<2>{0.5, 0.5}, Point<2>{100.5, 0.7}, [&](const Cell<2>&) {
    ++probes;
    return 4;
  }));
  EXPECT_EQ(probes, 21);
  // A refusal anywhere is found: promises stop short of a refused cell.
  EXPECT_FALSE(WalkSegment<2>(Point<2>{0.5, 0.5}, Point<2>{100.5, 0.7}, [&](const Cell<2>& cell) {
    return cell[0] >= 50 ? -1 : std::max(0, 50 - cell[0] - 1);
  }));
}

// CellAtParameter claims only cells the walk visits: segments whose sample point lies on, a
// hair off, or just beyond the margin from a boundary (also far from the origin, where the
// rounding of the coordinates is coarse), at every parameter the cost samples.
template <int Dim>
void SampledCellsAreWalked(std::uint64_t seed, int count) {
  Rng rng(seed);
  constexpr double kTs[] = {0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875};  // (the cost uses 3)
  const double m = kSampleMargin;  // on a boundary, a hair off, at the margin, well inside
  const double offsets[] = {0.0, 1e-15, -1e-15, 1e-9, -1e-9, m, -m, 1.01 * m, -1.01 * m, 0.3, 0.5};
  int claimed = 0;
  for (int i = 0; i < count; ++i) {
    const double t = kTs[i % 7];
    const double base = i % 3 == 0 ? std::ldexp(1.0, 29) : 0.0;  // coordinates near 2^29
    Point<Dim> from{}, to{};
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = base + rng.Uniform(-10.0, 10.0);
      if (rng.Bernoulli(0.1)) from[axis] = std::round(from[axis]);  // a start on a boundary
      // The point at t lands near a boundary plus one of the offsets, or anywhere.
      const double target = rng.Bernoulli(0.8)
                                ? std::round(from[axis] + rng.Uniform(-8.0, 8.0)) +
                                      offsets[rng.UniformInt(std::uint64_t{std::size(offsets)})]
                                : from[axis] + rng.Uniform(-8.0, 8.0);
      to[axis] = rng.Bernoulli(0.1) ? from[axis] : from[axis] + (target - from[axis]) / t;
    }
    Cell<Dim> cell;
    if (!CellAtParameter<Dim>(from, to, t, cell)) continue;
    ++claimed;
    const std::vector<Cell<Dim>> walked = WalkCells<Dim>(from, to);
    ASSERT_TRUE(std::find(walked.begin(), walked.end(), cell) != walked.end())
        << ::testing::PrintToString(cell) << " at t = " << t << " of "
        << ::testing::PrintToString(from) << " -> " << ::testing::PrintToString(to);
    if (base == 0.0) {
      ASSERT_TRUE(BruteForceCells<Dim>(from, to).count(cell));
    }
  }
  EXPECT_GT(claimed, count / 4);  // the margin refuses only points near a boundary
}

TEST(SegmentCells, SampledCells2dAreWalked) { SampledCellsAreWalked<2>(23, 40000); }
TEST(SegmentCells, SampledCells3dAreWalked) { SampledCellsAreWalked<3>(24, 20000); }

}  // namespace
}  // namespace trajbench
