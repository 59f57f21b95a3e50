// The planners' grid nearest neighbours (algorithms/src/ompl/grid_neighbours.h): the same
// answers as the exhaustive search, in 2D and 3D, after insertions, removals and refinements,
// for queries inside and outside the box.
#include "algorithms/src/ompl/grid_neighbours.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <vector>

#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

using Point = std::vector<double>;

double Distance(const Point* a, const Point* b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a->size(); ++i) sum += ((*a)[i] - (*b)[i]) * ((*a)[i] - (*b)[i]);
  return std::sqrt(sum);
}

std::vector<double> Distances(const Point* q, const std::vector<const Point*>& found) {
  std::vector<double> d;
  for (const Point* p : found) d.push_back(Distance(q, p));
  return d;
}

// Points of the box [0, 10] x [-5, 5] (x [0, 1]), some queries beyond it.
void CompareWithExhaustive(int m) {
  Rng rng(7 + m);
  const auto draw = [&](double margin) {
    Point p(static_cast<std::size_t>(m));
    for (int a = 0; a < m; ++a) {
      const double lo = a == 0 ? 0.0 : a == 1 ? -5.0 : 0.0;
      const double hi = a == 0 ? 10.0 : a == 1 ? 5.0 : 1.0;
      p[static_cast<std::size_t>(a)] =
          lo - margin + (hi - lo + 2 * margin) * rng.Uniform();
    }
    return p;
  };
  std::vector<double> lower = {0.0, -5.0, 0.0}, upper = {10.0, 5.0, 1.0};
  lower.resize(static_cast<std::size_t>(m));
  upper.resize(static_cast<std::size_t>(m));
  detail::GridNeighbours<const Point*> grid(lower, upper, [](const Point* const& p) {
    return p->data();
  });
  ompl::NearestNeighborsLinear<const Point*> linear;
  grid.setDistanceFunction(Distance);
  linear.setDistanceFunction(Distance);

  std::vector<std::unique_ptr<Point>> points;
  for (int i = 0; i < 3000; ++i) {
    points.push_back(std::make_unique<Point>(draw(0.0)));
    grid.add(points.back().get());
    linear.add(points.back().get());
    if (i % 7 == 3) {  // remove an earlier point now and then
      const Point* gone = points[static_cast<std::size_t>(i / 2)].get();
      EXPECT_EQ(grid.remove(gone), linear.remove(gone));
    }
    if (i % 97 != 0) continue;
    for (int q = 0; q < 5; ++q) {
      const Point query = draw(q == 0 ? 3.0 : 0.0);
      SCOPED_TRACE("m " + std::to_string(m) + ", size " + std::to_string(grid.size()));
      ASSERT_EQ(grid.size(), linear.size());
      EXPECT_EQ(Distance(&query, grid.nearest(&query)), Distance(&query, linear.nearest(&query)));
      for (const std::size_t k : {1u, 5u, 30u}) {
        std::vector<const Point*> a, b;
        grid.nearestK(&query, k, a);
        linear.nearestK(&query, k, b);
        EXPECT_EQ(Distances(&query, a), Distances(&query, b)) << "k " << k;
      }
      for (const double r : {0.3, 1.5}) {
        std::vector<const Point*> a, b;
        grid.nearestR(&query, r, a);
        linear.nearestR(&query, r, b);
        EXPECT_EQ(Distances(&query, a), Distances(&query, b)) << "r " << r;
      }
    }
  }
  std::vector<const Point*> listed, expected;
  grid.list(listed);
  linear.list(expected);
  EXPECT_EQ(listed, expected);  // in the order of insertion
  grid.clear();
  EXPECT_EQ(grid.size(), 0u);
  EXPECT_THROW(grid.nearest(points.front().get()), ompl::Exception);
}

TEST(GridNeighbours, AnswersAsTheExhaustiveSearchIn2D) { CompareWithExhaustive(2); }
TEST(GridNeighbours, AnswersAsTheExhaustiveSearchIn3D) { CompareWithExhaustive(3); }

TEST(GridNeighbours, BreaksTiesByInsertionOrder) {
  const Point a{1, 1}, b{3, 1}, q{2, 1};
  detail::GridNeighbours<const Point*> grid({0, 0}, {4, 4},
                                            [](const Point* const& p) { return p->data(); });
  grid.setDistanceFunction(Distance);
  grid.add(&b);
  grid.add(&a);
  std::vector<const Point*> found;
  grid.nearestK(&q, 2, found);
  EXPECT_EQ(found, (std::vector<const Point*>{&b, &a}));
  EXPECT_EQ(grid.nearest(&q), &b);
}

}  // namespace
}  // namespace trajbench
