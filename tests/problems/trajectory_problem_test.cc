#include "trajbench/problems/trajectory_problem.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/segment_cells.h"

// Counts heap allocations, to check that Evaluate makes none. (GCC cannot see that the
// replaced operator new returns malloc's memory, hence the silenced mismatch warning.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's buffer uses them): otherwise they stay ASan's,
// and the replaced delete frees their memory with free(), an alloc-dealloc mismatch.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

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
  const long before = g_allocations.load();
  for (Eigen::Index j = 0; j < population.cols(); ++j)
    sum += problem.Evaluate(std::span<const double>(population.col(j).data(), 6));
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(sum, 0);
  Eigen::VectorXd one(population.cols()), two(population.cols());
  problem.EvaluateBatch(population, one, 1);
  problem.EvaluateBatch(population, two, 2);
  EXPECT_EQ(one, two);
}

TEST(GridTrajectoryProblem, RefusesMismatchedBounds) {
  auto grid = CellGrid<2>::Covering({0, 0}, {10, 10}, {1, 1});
  EXPECT_THROW(GridTrajectoryProblem<2>("bad", grid, {1, 1}, {9, 1}, 2, CostWeights{},
                                        Bounds{{0, 0}, {10, 10}}, "mm"),
               InputError);
}

}  // namespace
}  // namespace trajbench
