#include "trajbench/problems/trajectory_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/clearance.h"
#include "trajbench/problems/committed_reference.h"
#include "trajbench/problems/detail/reference_cost.h"
#include "trajbench/problems/detail/segment_cells.h"
#include "trajbench/problems/detail/segment_rows.h"
#include "trajbench/problems/register.h"
#include "trajbench/testing/conformance.h"

namespace trajbench {
namespace {

// A 10 x 10 mm domain in 1 mm cells, all free but for a wall of cells x in [4, 6), y in [0, 5).
GridTrajectoryProblem<2> WallProblem(int n = 1) {
  auto grid = CellGrid<2>::Covering({0, 0}, {10, 10}, {1, 1});
  grid.Fill([](const Cell<2>& c) { return !(c[0] >= 4 && c[0] < 6 && c[1] < 5); }, 1);
  return GridTrajectoryProblem<2>(
      "wall", grid, {1, 1}, {9, 1}, n, CostWeights{},
      Bounds{std::vector<double>(2 * n, 0), std::vector<double>(2 * n, 10)}, "mm");
}

TEST(GridTrajectoryProblem, CostFollowsEquationsThreeAndSix) {
  const auto problem = WallProblem();
  // Around the wall's top: (1, 1) -> (5, 9.5) -> (9, 1). Each segment: rho = 8.5,
  // length sqrt(4^2 + 8.5^2); F = 2 (8.5 + 0.1 sqrt(88.25)).
  const std::vector<double> over{5, 9.5};
  const double length = std::sqrt(16 + 72.25);
  EXPECT_TRUE(problem.IsFeasible(over));
  EXPECT_NEAR(problem.Evaluate(over), 2 * (8.5 + 0.1 * length), 1e-12);
  // Through the wall: (1, 1) -> (5, 1) -> (9, 1), both segments outside:
  // F' = F + 2 (5 * 4 + 500).
  const std::vector<double> through{5, 1};
  EXPECT_FALSE(problem.IsFeasible(through));
  EXPECT_NEAR(problem.Evaluate(through), 2 * (4 + 0.1 * 4) + 2 * (5 * 4 + 500), 1e-12);
  const TrajectoryReport report = problem.EvaluateDetailed(through);
  EXPECT_NEAR(report.cost, 2 * (4 + 0.1 * 4), 1e-12);
  EXPECT_DOUBLE_EQ(report.penalised_cost, problem.Evaluate(through));
  EXPECT_FALSE(report.feasible);
  ASSERT_EQ(report.segments.size(), 2u);
  EXPECT_FALSE(report.segments[0].inside);
  EXPECT_DOUBLE_EQ(report.segments[0].chebyshev, 4);
  // (1, 1) -> (5, 1) runs along the boundary y = 1: cells x = 0..5 in rows 0 and 1.
  EXPECT_EQ(report.segments[0].cells, 12);
  EXPECT_EQ(report.vertices, (std::vector<std::vector<double>>{{1, 1}, {5, 1}, {9, 1}}));
  // Eq. (2): t = sum rho / omega_max.
  EXPECT_DOUBLE_EQ(report.Duration(2.0), 4.0);
}

TEST(GridTrajectoryProblem, CellsOutsideTheGridAreOutsideTheWorkspace) {
  const auto problem = WallProblem();
  EXPECT_FALSE(problem.SegmentInside({1, 1}, {1, 12}));  // leaves through the top
  EXPECT_FALSE(problem.SegmentInside({1, 1}, {1, 10}));  // ends on the grid's edge
  EXPECT_TRUE(problem.SegmentInside({1, 1}, {1, 9.99}));
  EXPECT_FALSE(problem.SegmentInside({0, 5}, {3, 5}));  // starts on the edge x = 0
  EXPECT_FALSE(problem.IsFeasible(std::vector<double>{-3, 5}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(problem.Evaluate(std::vector<double>{nan, 5}), std::numeric_limits<double>::infinity());
  EXPECT_FALSE(problem.IsFeasible(std::vector<double>{1e300, 5}));
}

TEST(GridTrajectoryProblem, DetailedEvaluationAgreesWithTheFastOne) {
  const auto problem = WallProblem(3);
  Rng rng(9);
  for (int i = 0; i < 500; ++i) {
    std::vector<double> x(6);
    for (double& v : x) v = rng.Uniform(-1, 11);
    const TrajectoryReport report = problem.EvaluateDetailed(x);
    EXPECT_DOUBLE_EQ(report.penalised_cost, problem.Evaluate(x));
    EXPECT_EQ(report.feasible, problem.IsFeasible(x));
    for (std::size_t s = 0; s < report.segments.size(); ++s) {
      const auto& a = report.vertices[s];
      const auto& b = report.vertices[s + 1];
      EXPECT_EQ(report.segments[s].inside, problem.SegmentInside({a[0], a[1]}, {b[0], b[1]}));
      std::int64_t cells = 0;
      TraverseSegment<2>({a[0], a[1]}, {b[0], b[1]}, [&](const Cell<2>&) { return ++cells > 0; });
      EXPECT_EQ(report.segments[s].cells, cells);
    }
  }
}

TEST(GridTrajectoryProblem, EvaluateAllocatesNothingAndIsThreadSafe) {
  const auto problem = WallProblem(3);
  Rng rng(10);
  Eigen::MatrixXd population(6, 4000);
  for (Eigen::Index j = 0; j < population.cols(); ++j)
    for (Eigen::Index i = 0; i < population.rows(); ++i) population(i, j) = rng.Uniform(0, 10);
  double sum = 0;
  // Not counted under the sanitizers (conformance::CountAllocations): only the rest is checked.
  const auto allocations = conformance::CountAllocations([&] {
    for (Eigen::Index j = 0; j < population.cols(); ++j)
      sum += problem.Evaluate(std::span<const double>(population.col(j).data(), 6));
  });
  if (allocations) {
    EXPECT_EQ(*allocations, 0);
  }
  EXPECT_GT(sum, 0);
  Eigen::VectorXd one(population.cols()), two(population.cols());
  problem.EvaluateBatch(population, one, 1);
  problem.EvaluateBatch(population, two, 2);
  EXPECT_EQ(one, two);
}

// The member cells of `grid` with a face neighbour outside.
template <int Dim>
std::vector<Cell<Dim>> EdgeCells(const CellGrid<Dim>& grid) {
  std::vector<Cell<Dim>> edge;
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) {
    const Cell<Dim> cell = grid.CellAt(i);
    if (!grid.Contains(cell)) continue;
    bool at_edge = false;
    for (int axis = 0; axis < Dim && !at_edge; ++axis) {
      for (int step : {-1, 1}) {
        Cell<Dim> neighbour = cell;
        neighbour[axis] += step;
        at_edge = at_edge || !grid.Contains(neighbour);
      }
    }
    if (at_edge) edge.push_back(cell);
  }
  return edge;
}

// A segment given by its ends a and b in grid coordinates: the real ends, and the grid ends
// that the cost itself sees (FromGrid then ToGrid round).
template <int Dim>
struct TestSegment {
  using Point = std::array<double, Dim>;
  Point from{}, to{}, u_from{}, u_to{};
  TestSegment(const CellGrid<Dim>& grid, const Point& a, const Point& b) {
    for (int axis = 0; axis < Dim; ++axis) {
      from[axis] = grid.FromGrid(axis, a[axis]);
      to[axis] = grid.FromGrid(axis, b[axis]);
      u_from[axis] = grid.ToGrid(axis, from[axis]);
      u_to[axis] = grid.ToGrid(axis, to[axis]);
    }
  }
  // B collected the paper's way (detail::CollectSegmentCells), every cell tested.
  bool ReferenceInside(const CellGrid<Dim>& grid) const {
    bool inside = true;
    for (const Cell<Dim>& cell : detail::CollectSegmentCells<Dim>(u_from, u_to))
      inside = inside && grid.Contains(cell);
    return inside;
  }
};

// The fast segment test (the walk with its jumps) against the definition, on the real tasks:
// B collected the paper's way (detail::CollectSegmentCells), every cell tested. 10^5 random
// segments per task, most of them at the workspace's edge: uniform ones in and around the grid,
// ones starting in a boundary cell (a member cell with a neighbour outside), ones whose ends lie
// exactly on cell corners or edges there, a hair (1e-9 cells) off them, or on an axis-aligned
// line through a corner. Any faster walk must keep every verdict.
template <int Dim>
void ExpectSegmentVerdictsMatchDefinition(const GridTrajectoryProblem<Dim>& problem,
                                          std::uint64_t seed) {
  using Point = std::array<double, Dim>;
  const CellGrid<Dim>& grid = problem.workspace();
  const std::vector<Cell<Dim>> edge = EdgeCells(grid);
  ASSERT_FALSE(edge.empty());
  Rng rng(seed);
  const auto near_edge = [&](int kind) {
    const Cell<Dim>& cell = edge[rng.UniformInt(edge.size())];
    Point u{};
    for (int axis = 0; axis < Dim; ++axis) {
      const double corner = cell[axis] + static_cast<double>(rng.UniformInt(2));
      switch (kind) {
        case 0:
          u[axis] = cell[axis] + rng.Uniform(-1.0, 2.0);
          break;  // around the cell
        case 1:
          u[axis] = corner;
          break;  // on a corner
        default:
          u[axis] = corner + (rng.UniformInt(2) ? 1e-9 : -1e-9);  // a hair off it
      }
    }
    return u;
  };
  constexpr int kSegments = 100000;
  int inside = 0;
  for (int i = 0; i < kSegments; ++i) {
    Point a{}, b{};
    const int kind = i % 5;
    if (kind == 0) {  // uniform in the grid's box and a little around it
      for (int axis = 0; axis < Dim; ++axis) {
        a[axis] = rng.Uniform(-2.0, grid.size()[axis] + 2.0);
        b[axis] = rng.Uniform(-2.0, grid.size()[axis] + 2.0);
      }
    } else {
      a = near_edge(kind % 3);  // kinds 1 and 4 on a corner, 2 a hair off one, 3 around it
      const double reach = kind == 4 ? 24.0 : 5.0;  // cells
      for (int axis = 0; axis < Dim; ++axis) b[axis] = a[axis] + rng.Uniform(-reach, reach);
      if (kind == 1) {  // corner to corner, half of them on a diagonal through corners
        const double run = static_cast<double>(rng.UniformInt(-5, 5));
        for (int axis = 0; axis < Dim; ++axis)
          b[axis] = i % 2 ? a[axis] + run * (axis % 2 ? -1.0 : 1.0) : std::round(b[axis]);
      }
      if (i % 11 == 0) {  // axis-aligned: every axis but one still, on a boundary line
        const int moving = static_cast<int>(rng.UniformInt(Dim));
        for (int axis = 0; axis < Dim; ++axis)
          if (axis != moving) b[axis] = a[axis];
      }
    }
    const TestSegment<Dim> segment(grid, a, b);
    const auto& [from, to, u_from, u_to] = segment;
    bool expected = segment.ReferenceInside(grid);
    ASSERT_EQ(problem.SegmentInside(from, to), expected)
        << problem.name() << " segment " << i << " (kind " << kind << ")";
    inside += expected;
  }
  // Both verdicts are well represented, so neither side of the walk goes untested.
  EXPECT_GT(inside, kSegments / 20);
  EXPECT_LT(inside, kSegments - kSegments / 20);
}

// Calls check(task, seed) on each built-in grid task with its default options, the seeds
// first + 1, first + 2, ...
template <typename Check>
void ForEveryTask(std::uint64_t seed, Check&& check) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  for (const std::string name : {"delta2d", "delta3d", "maze2d", "maze3d"}) {
    SCOPED_TRACE(name);
    const auto problem = registry.Create(name, nlohmann::json::object());
    if (const auto* task = dynamic_cast<const GridTrajectoryProblem<2>*>(problem.get())) {
      check(*task, ++seed);
    } else {
      check(dynamic_cast<const GridTrajectoryProblem<3>&>(*problem), ++seed);
    }
  }
}

TEST(GridTrajectoryProblem, SegmentVerdictsMatchTheDefinitionOnEveryTask) {
  ForEveryTask(31, [](const auto& task, std::uint64_t seed) {
    ExpectSegmentVerdictsMatchDefinition(task, seed);
  });
}

// The acceptance by cover (WalkInside: the boxes of a segment's halves, and of their halves,
// each cut point also a sample) against the definition (the reference, which the walk over every
// cell agrees with here too), 10^5 segments per task around the workspace's edge, where
// pieces' boxes just miss or just meet outside cells: a cut point (parameter k / 2^j, j <= 7,
// the cover's depth; a sparse box's in 2D stops at 3) on a corner of an edge cell, or 1e-9,
// 2^-16 or 1.01 * 2^-16 of a cell off it (the sample margin); a segment through such a corner
// at any parameter, half of them on a diagonal (through a corner at every step); and ends on
// corners with an integer run of a multiple of 2^j cells, so that the cut points fall on
// corners too. Reaches of 6, 16 and 40 cells, so that several halvings are needed.
template <int Dim>
void ExpectCoverVerdictsMatchTheDefinition(const GridTrajectoryProblem<Dim>& problem,
                                           std::uint64_t seed) {
  using Point = std::array<double, Dim>;
  const CellGrid<Dim>& grid = problem.workspace();
  const ClearanceGrid<Dim> clearance(grid);
  const std::vector<Cell<Dim>> edge = EdgeCells(grid);
  ASSERT_FALSE(edge.empty());
  Rng rng(seed);
  constexpr int kSegments = 100000;
  int inside = 0, inside_past_box = 0;
  for (int i = 0; i < kSegments; ++i) {
    const Cell<Dim>& cell = edge[rng.UniformInt(edge.size())];
    static constexpr double kReaches[] = {6.0, 16.0, 40.0};  // cells
    const double reach = kReaches[rng.UniformInt(3)];
    Point corner{}, run{};
    for (int axis = 0; axis < Dim; ++axis) {
      corner[axis] = cell[axis] + static_cast<double>(rng.UniformInt(2));
      run[axis] = rng.Uniform(-reach, reach);
    }
    const int levels = 1 + static_cast<int>(rng.UniformInt(7));
    const double scale = std::ldexp(1.0, -levels);
    double t = scale * static_cast<double>(2 * rng.UniformInt(std::size_t{1} << (levels - 1)) + 1);
    const int kind = i % 4;
    if (kind == 1) {  // off the corner by a hair or about the sample margin
      static constexpr double kOffsets[] = {1e-9, kSampleMargin, 1.01 * kSampleMargin};
      for (int axis = 0; axis < Dim; ++axis)
        corner[axis] += (rng.UniformInt(2) ? 1 : -1) * kOffsets[rng.UniformInt(3)];
    } else if (kind == 2) {  // through the corner at any parameter, half on a diagonal
      t = rng.Uniform(0.0, 1.0);
      if (i % 8 == 2)
        for (int axis = 1; axis < Dim; ++axis)
          run[axis] = (rng.UniformInt(2) ? 1 : -1) * std::abs(run[0]);
    } else if (kind == 3) {  // ends on corners, the cut points too
      const double unit = std::ldexp(1.0, static_cast<int>(rng.UniformInt(6)));
      for (int axis = 0; axis < Dim; ++axis)
        run[axis] = unit * static_cast<double>(rng.UniformInt(-40, 40) / static_cast<int>(unit));
    }
    Point a{}, b{};
    for (int axis = 0; axis < Dim; ++axis) {
      a[axis] = kind == 3 ? corner[axis] : corner[axis] - t * run[axis];
      b[axis] = a[axis] + run[axis];
    }
    const TestSegment<Dim> segment(grid, a, b);
    const auto& [from, to, u_from, u_to] = segment;
    const bool expected = segment.ReferenceInside(grid);
    // The walk over every cell, what the cost has always returned, agrees with the reference on
    // these segments too, which pass within rounding of cell corners (the reference places each
    // crossing point by the crossing times, as the walk does: reference_cost.cc).
    const bool walked =
        TraverseSegment<Dim>(u_from, u_to, [&](const Cell<Dim>& c) { return grid.Contains(c); });
    ASSERT_EQ(walked, expected) << problem.name() << " segment " << i << " (kind " << kind << ")";
    ASSERT_EQ(problem.SegmentInside(from, to), expected)
        << problem.name() << " segment " << i << " (kind " << kind << ")";
    inside += expected;
    if (expected) {  // accepted, but not by the whole segment's box: a cover or the walk
      Cell<Dim> lower, upper;
      for (int axis = 0; axis < Dim; ++axis) {
        lower[axis] = static_cast<int>(std::ceil(std::min(u_from[axis], u_to[axis]))) - 1;
        upper[axis] = static_cast<int>(std::floor(std::max(u_from[axis], u_to[axis])));
      }
      inside_past_box += clearance.BoxOutside(lower, upper) != 0;
    }
  }
  EXPECT_GT(inside, kSegments / 20);
  EXPECT_LT(inside, kSegments - kSegments / 20);
  EXPECT_GT(inside_past_box, kSegments / 100);
}

TEST(GridTrajectoryProblem, CoverVerdictsMatchTheDefinitionOnEveryTask) {
  ForEveryTask(71, [](const auto& task, std::uint64_t seed) {
    ExpectCoverVerdictsMatchTheDefinition(task, seed);
  });
}

// The 2D test by rows (SegmentRows, detail/segment_rows.h) against the walk over every cell,
// 10^5 segments per 2D task at the workspace's edge, in every direction: ends on cell corners
// with integer runs of up to 40 cells (rows' ends then fall on corners or exactly between them),
// flat ones among them; ends 1e-9, 2^-17, 2^-16 or 1.01 * 2^-16 of a cell off a corner (the
// rows' margin); segments through a corner at any parameter; segments along a boundary line.
// Every verdict the rows give is the walk's, and they give one for most segments.
template <int Dim>
void ExpectRowVerdictsMatchTheWalk(const GridTrajectoryProblem<Dim>& problem, std::uint64_t seed) {
  if constexpr (Dim == 2) {
    using Point = std::array<double, 2>;
    const CellGrid<2>& grid = problem.workspace();
    const ClearanceGrid<2> clearance(grid);
    const std::vector<Cell<2>> edge = EdgeCells(grid);
    ASSERT_FALSE(edge.empty());
    Rng rng(seed);
    constexpr int kSegments = 100000;
    int inside = 0, decided = 0, decided_outside = 0;
    for (int i = 0; i < kSegments; ++i) {
      const Cell<2>& cell = edge[rng.UniformInt(edge.size())];
      Point corner{}, run{};
      const int reach = static_cast<int>(rng.UniformInt(1, kMostRows));
      for (int axis = 0; axis < 2; ++axis) {
        corner[axis] = cell[axis] + static_cast<double>(rng.UniformInt(2));
        run[axis] = static_cast<double>(rng.UniformInt(-reach, reach));
      }
      if (i % 3 == 0) run[rng.UniformInt(2)] = static_cast<double>(rng.UniformInt(-3, 3));  // flat
      Point a = corner, b{};
      const int kind = i % 5;
      if (kind == 1) {  // the ends off corners by a hair or about the margin
        static constexpr double kOffsets[] = {1e-9, kSampleMargin / 2, kSampleMargin,
                                              1.01 * kSampleMargin};
        for (int axis = 0; axis < 2; ++axis) {
          a[axis] += (rng.UniformInt(2) ? 1 : -1) * kOffsets[rng.UniformInt(4)];
          run[axis] += (rng.UniformInt(2) ? 1 : -1) * kOffsets[rng.UniformInt(4)];
        }
      } else if (kind == 2) {  // through the corner at any parameter
        const double t = rng.Uniform(0.0, 1.0);
        for (int axis = 0; axis < 2; ++axis) {
          run[axis] += rng.Uniform(-0.5, 0.5);
          a[axis] = corner[axis] - t * run[axis];
        }
      } else if (kind == 3) {  // along a boundary line, through corners or not
        run[rng.UniformInt(2)] = 0.0;
        if (i % 2) a[0] += rng.Uniform(-1.0, 1.0);
      }
      for (int axis = 0; axis < 2; ++axis) b[axis] = a[axis] + run[axis];
      const TestSegment<2> segment(grid, a, b);
      const auto& [from, to, u_from, u_to] = segment;
      const bool walked =
          TraverseSegment<2>(u_from, u_to, [&](const Cell<2>& c) { return grid.Contains(c); });
      ASSERT_EQ(problem.SegmentInside(from, to), walked)
          << problem.name() << " segment " << i << " (kind " << kind << ")";
      inside += walked;
      // SegmentRows' precondition: the span box lies in the grid.
      Cell<2> lower, upper;
      bool in_grid = true;
      for (int axis = 0; axis < 2; ++axis) {
        lower[axis] = -FloorToInt(-std::min(u_from[axis], u_to[axis])) - 1;
        upper[axis] = FloorToInt(std::max(u_from[axis], u_to[axis]));
        in_grid = in_grid && lower[axis] >= 0 && upper[axis] < grid.size()[axis];
      }
      if (!in_grid) continue;
      const RowVerdict rows = SegmentRows(clearance, u_from, u_to, lower, upper);
      if (rows == RowVerdict::kUnknown) continue;
      ASSERT_EQ(rows == RowVerdict::kInside, walked)
          << problem.name() << " segment " << i << " (kind " << kind << ") ("
          << ::testing::PrintToString(u_from) << " -> " << ::testing::PrintToString(u_to) << ")";
      ++decided;
      decided_outside += !walked;
    }
    EXPECT_GT(inside, kSegments / 20);
    EXPECT_LT(inside, kSegments - kSegments / 20);
    EXPECT_GT(decided, kSegments / 4);  // (a still minor axis, a span box past the grid or
                                        // past kMostRows rows go to the walk)
    EXPECT_GT(decided_outside, kSegments / 10);
    EXPECT_GT(decided - decided_outside, kSegments / 10);
  }
}

TEST(GridTrajectoryProblem, RowVerdictsMatchTheWalkOnEveryTask) {
  ForEveryTask(97, [](const auto& task, std::uint64_t seed) {
    ExpectRowVerdictsMatchTheWalk(task, seed);
  });
}

// The far end an ulp short of x = 9, where (9 - from) / (to - from) rounds to 1, and the
// column x = 9 outside: the segment does not reach it, and every path says so alike, the box
// test (flat: no outside cell in its box), the walk (sloped: cell (2, 1) in the box is outside,
// off the segment), the reference and the detailed report. (Before the far end's rule the walk
// took cell (9, 1): the sloped segment was refused, the flat one accepted.)
TEST(GridTrajectoryProblem, FarEndShortOfABoundaryKeepsEveryPathAlike) {
  auto grid = CellGrid<2>::Covering({0, 0}, {16, 16}, {1, 1});
  grid.Fill([](const Cell<2>& c) { return c[0] != 9 && !(c[0] == 2 && c[1] == 1); }, 1);
  const GridTrajectoryProblem<2> problem(
      "column", grid, {0.873, 0.5}, {15, 0.5}, 1, CostWeights{},
      Bounds{std::vector<double>(2, 0), std::vector<double>(2, 16)}, "mm");
  const std::array<double, 2> from{0.8730263032964585, 0.5};
  for (const double end_y : {0.5, 1.5}) {
    const std::array<double, 2> to{8.999999999999998, end_y};
    ASSERT_EQ((9.0 - from[0]) / (to[0] - from[0]), 1.0);
    const TestSegment<2> segment(grid, from, to);
    ASSERT_EQ(segment.u_to[0], to[0]);  // the grid coordinates are the points themselves
    EXPECT_TRUE(segment.ReferenceInside(grid)) << end_y;
    EXPECT_TRUE(problem.SegmentInside(from, to)) << end_y;
    bool inside = false;
    problem.CountSegmentCells(from, to, &inside);
    EXPECT_TRUE(inside) << end_y;
  }
}

// The verdict memo changes the work only: GA-like children (a parent's head, the other's
// tail, one coordinate moved) meet their parents' segments again, and every value equals the
// one with every segment walked. Two tasks with the same segments and different workspaces
// keep their own verdicts, also a task built after another one was destroyed (it may sit at
// the same address).
TEST(GridTrajectoryProblem, VerdictMemoChangesNoValue) {
  Rng rng(12);
  const auto wall = WallProblem(3);
  auto open_grid = CellGrid<2>::Covering({0, 0}, {10, 10}, {1, 1});
  open_grid.Fill([](const Cell<2>& c) { return c[1] < 8; }, 1);
  const GridTrajectoryProblem<2> open("open", open_grid, {1, 1}, {9, 1}, 3, CostWeights{},
                                      Bounds{std::vector<double>(6, 0), std::vector<double>(6, 10)},
                                      "mm");
  std::vector<std::vector<double>> parents(40, std::vector<double>(6));
  for (auto& parent : parents)
    for (double& v : parent) v = rng.Uniform(0, 10);
  int differ = 0;
  for (int i = 0; i < 4000; ++i) {
    const auto& a = parents[rng.UniformInt(parents.size())];
    const auto& b = parents[rng.UniformInt(parents.size())];
    std::vector<double> child(6);
    const std::size_t split = rng.UniformInt(6);
    for (std::size_t j = 0; j < 6; ++j) child[j] = j < split ? a[j] : b[j];
    if (i % 3 == 0) child[rng.UniformInt(6)] = rng.Uniform(0, 10);
    for (const GridTrajectoryProblem<2>* problem : {&wall, &open}) {
      const double memoised = problem->Evaluate(child);
      ASSERT_EQ(memoised, problem->EvaluateWithoutMemo(child)) << problem->name() << " " << i;
      ASSERT_EQ(memoised, problem->Evaluate(child));  // a second time: every segment a hit
      ASSERT_DOUBLE_EQ(memoised, detail::ReferencePenalisedCost<2>(*problem, child));
    }
    differ += wall.Evaluate(child) != open.Evaluate(child);
  }
  EXPECT_GT(differ, 100);  // the two workspaces' verdicts differ on many children
  // A task replaced by one with another workspace, in the same storage.
  auto replaced = std::make_unique<GridTrajectoryProblem<2>>(WallProblem(3));
  const std::vector<double> through{5, 1, 5, 2, 5, 3};
  const double with_wall = replaced->Evaluate(through);
  replaced.reset();
  replaced = std::make_unique<GridTrajectoryProblem<2>>(
      "open", open_grid, GridTrajectoryProblem<2>::Point{1, 1},
      GridTrajectoryProblem<2>::Point{9, 1}, 3, CostWeights{},
      Bounds{std::vector<double>(6, 0), std::vector<double>(6, 10)}, "mm");
  EXPECT_EQ(replaced->Evaluate(through), replaced->EvaluateWithoutMemo(through));
  EXPECT_LT(replaced->Evaluate(through), with_wall);
}

// The cover of a sparse box is tried or skipped by a record of how often it paid lately on the
// thread and task (trajectory_problem.cc, CoverRecord): a swarm within 2e-5 of the box around
// the committed optimum trains it one way (on delta2d most of its covers leave the segment to
// the walk, so the record turns them off), uniform candidates another. Evaluated in either
// order, on two instances of the task (each with a fresh record), every value is the same to
// the bit. (Checked to fail when skipped covers are made to accept.)
TEST(GridTrajectoryProblem, CoverRecordChangesNoValue) {
  ForEveryTask(40, [](const auto& task, std::uint64_t seed) {
    ProblemRegistry registry("problem");
    RegisterBuiltinProblems(registry);
    nlohmann::json resolved;
    const auto twin = registry.Create(task.name(), nlohmann::json::object(), &resolved);
    Rng rng(seed);
    const Bounds& bounds = task.bounds();
    const auto dimension = static_cast<std::size_t>(task.dimension());
    // The swarm converges on the committed optimum, which passes obstacles' corners closely.
    const auto reference = FindCommittedReference(task.name(), resolved);
    ASSERT_TRUE(reference.has_value());
    const std::vector<double>& centre = reference->x;
    std::vector<std::vector<double>> swarm, uniform;
    for (int i = 0; i < 1500; ++i) {
      std::vector<double> near(dimension), anywhere(dimension);
      for (std::size_t j = 0; j < dimension; ++j) {
        const double width = bounds.upper[j] - bounds.lower[j];
        near[j] = std::clamp(centre[j] + rng.Uniform(-2e-5, 2e-5) * width, bounds.lower[j],
                             bounds.upper[j]);
        anywhere[j] = rng.Uniform(bounds.lower[j], bounds.upper[j]);
      }
      swarm.push_back(near);
      uniform.push_back(anywhere);
    }
    std::vector<double> first, second;  // swarm then uniform on `task`, the reverse on `twin`
    for (const auto* set : {&swarm, &uniform})
      for (const auto& x : *set) first.push_back(task.EvaluateWithoutMemo(x));
    for (const auto* set : {&uniform, &swarm})
      for (const auto& x : *set) second.push_back(twin->Evaluate(x));
    std::rotate(second.begin(), second.begin() + static_cast<std::ptrdiff_t>(uniform.size()),
                second.end());
    int inside = 0, outside = 0;  // segments: both verdicts must occur for the test to mean much
    for (std::size_t i = 0; i < first.size(); ++i) {
      ASSERT_EQ(first[i], second[i]) << i;
      const auto& x = i < swarm.size() ? swarm[i] : uniform[i - swarm.size()];
      const TrajectoryReport report = task.EvaluateDetailed(x);
      ASSERT_DOUBLE_EQ(first[i], report.penalised_cost) << i;
      for (const auto& segment : report.segments) ++(segment.inside ? inside : outside);
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
  });
}

TEST(GridTrajectoryProblem, RefusesMismatchedBounds) {
  auto grid = CellGrid<2>::Covering({0, 0}, {10, 10}, {1, 1});
  EXPECT_THROW(GridTrajectoryProblem<2>("bad", grid, {1, 1}, {9, 1}, 2, CostWeights{},
                                        Bounds{{0, 0}, {10, 10}}, "mm"),
               InputError);
}

}  // namespace
}  // namespace trajbench
