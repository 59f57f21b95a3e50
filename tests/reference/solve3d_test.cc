#include "trajbench/reference/solve3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "tests/support/grid_support.h"
#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/reference/geodesic3d.h"

namespace trajbench {
namespace {

using Point = std::array<double, 3>;
using Box3 = test_support::CellBox3;

// A size^3 grid of unit cells (real coordinates = grid coordinates), every cell free except
// the given boxes.
std::unique_ptr<GridTrajectoryProblem<3>> MakeTask(int size, const std::vector<Box3>& blocked,
                                                   const Point& start, const Point& end, int n) {
  CellGrid<3> grid = test_support::BoxedGrid(size, blocked);
  Bounds bounds{std::vector<double>(static_cast<std::size_t>(3 * n), 0.0),
                std::vector<double>(static_cast<std::size_t>(3 * n), double(size))};
  return std::make_unique<GridTrajectoryProblem<3>>("box3d", std::move(grid), start, end, n,
                                                    CostWeights{}, bounds, "u");
}

// A limit that does not bind on these grids (so that the tests do not depend on the machine's
// load): the solve ends after a few rounds of a small branch and bound.
ReferenceOptions QuickOptions(double seconds = 120.0) {
  ReferenceOptions options;
  options.time_limit_seconds = seconds;
  options.threads = 2;
  return options;
}

Reference3dSettings QuickSettings(int rounds = 10) {
  Reference3dSettings settings;
  settings.box_budget = 1500;
  settings.max_rounds = rounds;
  return settings;
}

// The exact minimum of F over feasible trajectories whose free vertices lie on the lattice
// {(i + 1/2) step}^3: every lattice tuple, enumerated through a DP over the visible pairs.
double LatticeOptimum(const GridTrajectoryProblem<3>& task, double step) {
  const int size = task.workspace().size()[0];
  std::vector<Point> points;
  const int count = static_cast<int>(std::floor(size / step));
  for (int k = 0; k < count; ++k)
    for (int j = 0; j < count; ++j)
      for (int i = 0; i < count; ++i) {
        const Point p{(i + 0.5) * step, (j + 0.5) * step, (k + 0.5) * step};
        if (task.SegmentInside(p, p)) points.push_back(p);
      }
  const Point start{task.start()[0], task.start()[1], task.start()[2]};
  const Point end{task.end()[0], task.end()[1], task.end()[2]};
  const double epsilon = task.weights().epsilon;
  const auto norm = [&](const Point& a, const Point& b) {
    double chebyshev = 0.0, squares = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      chebyshev = std::max(chebyshev, std::abs(b[axis] - a[axis]));
      squares += (b[axis] - a[axis]) * (b[axis] - a[axis]);
    }
    return chebyshev + epsilon * std::sqrt(squares);
  };
  const std::size_t m = points.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best(m, inf);
  for (std::size_t v = 0; v < m; ++v)
    if (task.SegmentInside(start, points[v])) best[v] = norm(start, points[v]);
  for (int hop = 2; hop <= task.free_vertices(); ++hop) {
    std::vector<double> next(m, inf);
    for (std::size_t v = 0; v < m; ++v)
      for (std::size_t u = 0; u < m; ++u) {
        if (!(best[u] + norm(points[u], points[v]) < next[v])) continue;
        if (task.SegmentInside(points[u], points[v]))
          next[v] = best[u] + norm(points[u], points[v]);
      }
    best = next;
  }
  double optimum = inf;
  for (std::size_t v = 0; v < m; ++v)
    if (best[v] + norm(points[v], end) < optimum && task.SegmentInside(points[v], end))
      optimum = best[v] + norm(points[v], end);
  return optimum;
}

void ExpectBracketHolds(const GridTrajectoryProblem<3>& task, const ReferenceBracket& b) {
  ASSERT_TRUE(std::isfinite(b.upper_bound));
  ASSERT_EQ(b.x.size(), static_cast<std::size_t>(3 * task.free_vertices()));
  EXPECT_TRUE(task.IsFeasible(b.x));
  EXPECT_EQ(task.Evaluate(b.x), b.upper_bound);
  EXPECT_LE(b.lower_bound, b.upper_bound);
  EXPECT_GE(b.relative_gap(), 0.0);
}

TEST(SolveReference3d, OneBoxOneVertexAgreesWithTheLattice) {
  // A cube in the way of the straight line; one free vertex goes around it.
  const auto task = MakeTask(14, {{5, 9, 4, 10, 4, 10}}, {1.5, 7.0, 7.0}, {12.5, 7.0, 7.0}, 1);
  ASSERT_FALSE(task->SegmentInside({1.5, 7.0, 7.0}, {12.5, 7.0, 7.0}));
  const ReferenceBracket b = SolveReference3d(*task, QuickOptions(), QuickSettings());
  ExpectBracketHolds(*task, b);
  const double step = 0.25;
  const double lattice = LatticeOptimum(*task, step);
  // The solver is as good as the lattice, the lattice within its resolution of the solver,
  // and nothing on the lattice beats the LB.
  EXPECT_LE(b.upper_bound, lattice + 1e-9);
  EXPECT_LE(lattice - b.upper_bound, 2 * step * (1 + 0.1 * std::sqrt(3.0)));
  EXPECT_GE(lattice, b.lower_bound);
  EXPECT_GT(b.lower_bound, 11.0 * (1 + 0.1));  // better than N(end - start)
}

TEST(SolveReference3d, TwoBoxesTwoVerticesAgreeWithTheLattice) {
  // Two staggered walls: the path weaves between them.
  const auto task = MakeTask(10, {{3, 4, 0, 6, 0, 10}, {6, 7, 4, 10, 0, 10}}, {1.5, 1.5, 5.0},
                             {8.5, 8.5, 5.0}, 2);
  const ReferenceBracket b = SolveReference3d(*task, QuickOptions(), QuickSettings(4));
  ExpectBracketHolds(*task, b);
  const double step = 0.5;
  const double lattice = LatticeOptimum(*task, step);
  EXPECT_LE(b.upper_bound, lattice + 1e-9);
  EXPECT_LE(lattice - b.upper_bound, 2 * 2 * step * (1 + 0.1 * std::sqrt(3.0)));
  EXPECT_GE(lattice, b.lower_bound);
  EXPECT_GT(b.lower_bound, 7.0 * (1 + 0.1 * std::sqrt(2.0)));  // better than N(end - start)
}

TEST(SolveReference3d, NoRandomFeasibleTrajectoryBeatsTheLowerBound) {
  const auto task = MakeTask(10, {{3, 7, 2, 8, 0, 7}}, {1.5, 5.0, 3.0}, {8.5, 5.0, 3.0}, 2);
  const ReferenceBracket b = SolveReference3d(*task, QuickOptions(), QuickSettings());
  ExpectBracketHolds(*task, b);
  Rng rng(10);
  int feasible = 0;
  double least = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 200000 && feasible < 3000; ++trial) {
    std::vector<double> x(6);
    for (std::size_t k = 0; k < 6; ++k) {
      // Half near the UB trajectory (where the LB is tight), half anywhere.
      x[k] = trial % 2 ? rng.Uniform(0.0, 10.0) : b.x[k] + rng.Normal(0.0, 0.3);
    }
    if (!task->IsFeasible(x)) continue;
    ++feasible;
    least = std::min(least, task->Evaluate(x));
    ASSERT_GE(task->Evaluate(x), b.lower_bound) << "trial " << trial;
  }
  EXPECT_GE(feasible, 3000);
  EXPECT_GE(least, b.upper_bound - 1e-9);  // the UB's polish is as good as random sampling
}

TEST(SolveReference3d, AWallWithoutAGapIsProvenUnreachable) {
  const auto task = MakeTask(8, {{3, 5, 0, 8, 0, 8}}, {1.5, 4.0, 4.0}, {6.5, 4.0, 4.0}, 2);
  const ReferenceBracket b = SolveReference3d(*task, QuickOptions(), QuickSettings());
  EXPECT_TRUE(b.x.empty());
  EXPECT_EQ(b.upper_bound, std::numeric_limits<double>::infinity());
  EXPECT_EQ(b.lower_bound, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(b.certified);
}

TEST(SolveReference3d, AZeroTimeLimitGivesSoundBoundsNotCertified) {
  const auto task = MakeTask(12, {{4, 8, 3, 9, 3, 9}}, {1.5, 6.0, 6.0}, {10.5, 6.0, 6.0}, 2);
  int calls = 0;
  ReferenceOptions options = QuickOptions(0.0);
  options.progress = [&](const ReferenceBracket&) { ++calls; };
  const ReferenceBracket b = SolveReference3d(*task, options);
  // No time for the UB phase: no trajectory (or, if one was found, a real one).
  if (std::isfinite(b.upper_bound)) ExpectBracketHolds(*task, b);
  EXPECT_FALSE(b.certified);
  EXPECT_DOUBLE_EQ(b.lower_bound, 9.9);  // only N(end - start) = 9 + 0.1 * 9
  EXPECT_GE(calls, 1);
}

// The limit holds for the whole solve, the UB phase included (it once ignored it): on a grid
// whose visibility matrix alone takes longer than the limit, the solve stops near the limit
// with valid bounds, marked not certified, and the progress bounds only ever tighten.
TEST(SolveReference3d, TheTimeLimitHoldsForTheWholeSolve) {
  const auto task = MakeTask(48, {{10, 38, 8, 40, 0, 30}, {20, 28, 0, 20, 30, 44}},
                             {4.5, 24.0, 20.0}, {43.5, 24.0, 20.0}, 3);
  const double limit = 1.0;
  double last_lb = 0.0, last_ub = std::numeric_limits<double>::infinity();
  bool monotone = true;
  ReferenceOptions options = QuickOptions(limit);
  options.progress = [&](const ReferenceBracket& b) {
    monotone = monotone && b.lower_bound >= last_lb && b.upper_bound <= last_ub;
    last_lb = b.lower_bound;
    last_ub = b.upper_bound;
  };
  const ReferenceBracket b = SolveReference3d(*task, options);
  // Slack for a loaded machine: the deadline is checked every row of a DP layer.
  EXPECT_LT(b.seconds, limit + 3.0);
  EXPECT_FALSE(b.certified);
  EXPECT_TRUE(monotone);
  EXPECT_GE(b.lower_bound, 39.0 * 1.1 - 1e-9);  // at least N(end - start)
  if (std::isfinite(b.upper_bound)) ExpectBracketHolds(*task, b);
}

// Certified means the gap target is met: a single vertex around one cube, run to the end.
TEST(SolveReference3d, CertifiedWhenTheGapTargetIsMet) {
  const auto task = MakeTask(14, {{5, 9, 4, 10, 4, 10}}, {1.5, 7.0, 7.0}, {12.5, 7.0, 7.0}, 1);
  const ReferenceBracket b = SolveReference3d(*task, QuickOptions(), QuickSettings(40));
  ExpectBracketHolds(*task, b);
  EXPECT_TRUE(b.certified) << "LB " << b.lower_bound << " UB " << b.upper_bound;
  EXPECT_LE(b.relative_gap(), Reference3dSettings{}.target_gap);
  EXPECT_GE(LatticeOptimum(*task, 0.25), b.lower_bound);
}

// The geodesic bound (geodesic3d.h) comes first and lifts the LB above what one round of the
// box branch and bound proves alone, and it stays below the lattice's optimum. A wide plate:
// going round it costs L_inf length (5 sideways against 3.5 forwards), unlike a cube.
TEST(SolveReference3d, TheGeodesicBoundLiftsTheLowerBound) {
  const auto task = MakeTask(14, {{5, 8, 2, 12, 2, 12}}, {1.5, 7.0, 7.0}, {12.5, 7.0, 7.0}, 2);
  Reference3dSettings boxes_only = QuickSettings(1);
  boxes_only.geodesic_subdivision = 0;
  const ReferenceBracket without = SolveReference3d(*task, QuickOptions(), boxes_only);
  const ReferenceBracket with = SolveReference3d(*task, QuickOptions(), QuickSettings(1));
  ExpectBracketHolds(*task, with);
  EXPECT_GT(with.lower_bound, without.lower_bound);
  EXPECT_NE(with.lower_method.find("geodesic"), std::string::npos) << with.lower_method;
  const double chebyshev = ChebyshevPathBound(task->workspace(), {1.5, 7.0, 7.0}, {12.5, 7.0, 7.0},
                                              2, GeodesicClock::now() + std::chrono::hours(1));
  EXPECT_GE(with.lower_bound, (chebyshev + 0.1 * 11.0) * (1 - 1e-9));
  EXPECT_GE(LatticeOptimum(*task, 1.0), with.lower_bound);
}

TEST(SolveReference3d, RefusesTooManyVertices) {
  const auto task = MakeTask(6, {}, {1.5, 1.5, 1.5}, {4.5, 4.5, 4.5}, 9);
  try {
    SolveReference3d(*task, QuickOptions(), QuickSettings());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "box3d: the 3D reference solver takes at most 8 free vertices, got n = 9");
  }
}

}  // namespace
}  // namespace trajbench
