#include "trajbench/reference/solve2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/reference/solve.h"

namespace trajbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A w x h grid of unit cells at the origin, all free but the listed blocks [x0, x1) x [y0, y1).
std::unique_ptr<GridTrajectoryProblem<2>> HandMade(int w, int h,
                                                   const std::vector<std::array<int, 4>>& blocks,
                                                   const std::array<double, 2>& start,
                                                   const std::array<double, 2>& end, int n) {
  CellGrid<2> grid({w, h}, {0.0, 0.0}, {1.0, 1.0});
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) grid.Set({i, j}, true);
  for (const auto& b : blocks)
    for (int j = b[1]; j < b[3]; ++j)
      for (int i = b[0]; i < b[2]; ++i) grid.Set({i, j}, false);
  Bounds bounds{std::vector<double>(static_cast<std::size_t>(2 * n), 0.0),
                std::vector<double>(static_cast<std::size_t>(2 * n), 0.0)};
  for (int k = 0; k < n; ++k) {
    bounds.upper[static_cast<std::size_t>(2 * k)] = w;
    bounds.upper[static_cast<std::size_t>(2 * k + 1)] = h;
  }
  return std::make_unique<GridTrajectoryProblem<2>>("handmade", grid, start, end, n, CostWeights{},
                                                    bounds, "mm");
}

// The least F' over feasible trajectories whose vertices lie on the lattice of `step`.
double LatticeMinimum(const GridTrajectoryProblem<2>& problem, double step) {
  const auto& bounds = problem.bounds();
  std::vector<std::array<double, 2>> points;
  for (double y = bounds.lower[1] + step / 2; y < bounds.upper[1]; y += step)
    for (double x = bounds.lower[0] + step / 2; x < bounds.upper[0]; x += step)
      if (problem.SegmentInside({x, y}, {x, y})) points.push_back({x, y});
  const int n = problem.free_vertices();
  std::vector<double> x(static_cast<std::size_t>(2 * n));
  double best = kInf;
  std::vector<std::size_t> index(static_cast<std::size_t>(n), 0);
  while (true) {
    for (int k = 0; k < n; ++k) {
      x[static_cast<std::size_t>(2 * k)] = points[index[static_cast<std::size_t>(k)]][0];
      x[static_cast<std::size_t>(2 * k + 1)] = points[index[static_cast<std::size_t>(k)]][1];
    }
    if (problem.IsFeasible(x)) best = std::min(best, problem.Evaluate(x));
    int k = 0;
    while (k < n && ++index[static_cast<std::size_t>(k)] == points.size())
      index[static_cast<std::size_t>(k++)] = 0;
    if (k == n) break;
  }
  return best;
}

ReferenceOptions Quick() {
  ReferenceOptions options;
  options.time_limit_seconds = 60.0;
  return options;
}

void ExpectValidBracket(const GridTrajectoryProblem<2>& problem, const ReferenceBracket& b) {
  ASSERT_EQ(static_cast<int>(b.x.size()), problem.dimension());
  EXPECT_TRUE(problem.IsFeasible(b.x));
  EXPECT_EQ(problem.Evaluate(b.x), b.upper_bound);
  EXPECT_LE(b.lower_bound, b.upper_bound);
}

struct LatticeCase {
  int n;
  double step;
  std::vector<std::array<int, 4>> blocks;
};

class LatticeTest : public ::testing::TestWithParam<LatticeCase> {};

// The brute force over a lattice of vertex positions never goes below LB, and the solver's UB
// is at least as good as the lattice's best up to the lattice's resolution.
TEST_P(LatticeTest, BruteForceAgreesWithTheBracket) {
  const LatticeCase& c = GetParam();
  const auto problem = HandMade(8, 8, c.blocks, {0.5, 0.5}, {7.5, 7.5}, c.n);
  const ReferenceBracket bracket = SolveReference2d(*problem, Quick());
  ExpectValidBracket(*problem, bracket);
  const double brute = LatticeMinimum(*problem, c.step);
  ASSERT_TRUE(std::isfinite(brute));
  EXPECT_GE(brute, bracket.lower_bound - 1e-9);
  // UB <= (1 + gap) OPT <= (1 + gap) brute.
  EXPECT_LE(bracket.upper_bound, brute * (1.0 + bracket.relative_gap()) + 1e-9);
  // Within the lattice's reach: each vertex moves at most step / 2 per axis to a lattice
  // point, changing each of its two segments by at most (1 + epsilon * sqrt 2) * step / 2.
  // (The lattice point may be infeasible where the optimum hugs a corner, so this is loose.)
  EXPECT_LE(brute - bracket.upper_bound, 2.0 * c.n * 1.2 * c.step + 1.0);
  EXPECT_LE(bracket.relative_gap(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(HandMadeGrids, LatticeTest,
                         ::testing::Values(LatticeCase{1, 0.25, {{2, 2, 6, 6}}},
                                           LatticeCase{2, 0.5, {{2, 2, 6, 6}}},
                                           LatticeCase{2, 0.5, {{0, 3, 5, 4}}},
                                           LatticeCase{3, 1.0, {{2, 2, 6, 6}}}));

TEST(SolveReference2dTest, StraightLineIsExact) {
  const auto problem = HandMade(8, 8, {}, {0.5, 0.5}, {7.5, 3.5}, 2);
  const ReferenceBracket bracket = SolveReference2d(*problem, Quick());
  ExpectValidBracket(*problem, bracket);
  // N((7, 3)) = 7 + 0.1 * sqrt(58).
  EXPECT_NEAR(bracket.upper_bound, 7.0 + 0.1 * std::sqrt(58.0), 1e-9);
  EXPECT_NEAR(bracket.lower_bound, 7.0 + 0.1 * std::sqrt(58.0), 1e-9);
  EXPECT_TRUE(bracket.certified);
}

// One segment around a corner: the hop limit binds, so the box B&B must close the gap.
TEST(SolveReference2dTest, LinkLimitBindingIsClosedByTheBoxes) {
  const auto problem = HandMade(10, 10, {{0, 4, 7, 6}}, {1.5, 1.5}, {1.5, 8.5}, 1);
  const ReferenceBracket bracket = SolveReference2d(*problem, Quick());
  ExpectValidBracket(*problem, bracket);
  EXPECT_TRUE(bracket.certified) << bracket.lower_bound << " " << bracket.upper_bound;
  EXPECT_LE(bracket.relative_gap(), 1e-4);
  EXPECT_GE(LatticeMinimum(*problem, 0.125), bracket.lower_bound);
}

TEST(SolveReference2dTest, UnreachableEndIsProvenInfeasible) {
  const auto problem = HandMade(8, 8, {{4, 0, 5, 8}}, {0.5, 0.5}, {7.5, 7.5}, 2);
  const ReferenceBracket bracket = SolveReference2d(*problem, Quick());
  EXPECT_EQ(bracket.lower_bound, kInf);
  EXPECT_EQ(bracket.upper_bound, kInf);
  EXPECT_TRUE(bracket.x.empty());
  EXPECT_TRUE(bracket.certified);
  EXPECT_NE(bracket.lower_method.find("infeasible"), std::string::npos);
}

TEST(SolveReference2dTest, TinyTimeLimitGivesValidUncertifiedBounds) {
  const auto problem = HandMade(10, 10, {{0, 4, 7, 6}}, {1.5, 1.5}, {1.5, 8.5}, 1);
  ReferenceOptions options;
  options.time_limit_seconds = 1e-9;
  const ReferenceBracket bracket = SolveReference(*problem, options);
  EXPECT_FALSE(bracket.certified);
  EXPECT_LE(bracket.lower_bound, LatticeMinimum(*problem, 0.125));
}

TEST(SolveReferenceTest, RefusesBadOptions) {
  const auto problem = HandMade(8, 8, {}, {0.5, 0.5}, {7.5, 3.5}, 1);
  ReferenceOptions options;
  options.time_limit_seconds = 0.0;
  EXPECT_THROW(SolveReference(*problem, options), InputError);
  options.time_limit_seconds = 1.0;
  options.threads = 0;
  EXPECT_THROW(SolveReference(*problem, options), InputError);
}

}  // namespace
}  // namespace trajbench
