#include "trajbench/reference/geodesic3d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "tests/support/grid_support.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {
namespace {

using Point = std::array<double, 3>;
using Box3 = test_support::CellBox3;
using test_support::BoxedGrid;
constexpr double kInf = std::numeric_limits<double>::infinity();

GeodesicClock::time_point Never() { return GeodesicClock::now() + std::chrono::hours(1); }

// The cells (index units, of side 1 / sub of a grid cell) that hold the grid point u.
std::vector<std::array<int, 3>> Holding(const Point& u, int n) {
  std::vector<int> per_axis[3];
  for (int axis = 0; axis < 3; ++axis) {
    const int f = static_cast<int>(std::floor(u[axis]));
    for (int c : {f - 1, f})
      if (c >= 0 && c < n && u[axis] >= c && u[axis] <= c + 1) per_axis[axis].push_back(c);
  }
  std::vector<std::array<int, 3>> cells;
  for (int i : per_axis[0])
    for (int j : per_axis[1])
      for (int k : per_axis[2]) cells.push_back({i, j, k});
  return cells;
}

// The bounds of geodesic3d.h by plain breadth-first search over explicit neighbour lists:
// king moves (chebyshev = true), or layers (false): a cell joins layer d when some cell of layer
// d - 1 is within box distance `hop` of it and a walk of ceil(hop / side) + 2 king moves through
// present cells reaches it from layer d - 1; over sub-cells of side 1 / sub of a grid cell.
// Grid cubic, the same resolution on every axis.
double BruteForceBound(const CellGrid<3>& grid, const Point& start, const Point& end,
                       bool chebyshev, int sub, double hop) {
  const int size = grid.size()[0];
  const double r = grid.resolution()[0];
  const int n = size * sub;
  const double side = r / sub;
  const auto present = [&](const std::array<int, 3>& c) {
    return grid.Contains(Cell<3>{c[0] / sub, c[1] / sub, c[2] / sub});
  };
  const auto index = [&](const std::array<int, 3>& c) {
    return (static_cast<std::size_t>(c[2]) * n + c[1]) * n + c[0];
  };
  Point us, ue;
  for (int axis = 0; axis < 3; ++axis) {
    us[axis] = grid.ToGrid(axis, start[axis]) * sub;
    ue[axis] = grid.ToGrid(axis, end[axis]) * sub;
  }
  std::vector<std::array<int, 3>> all;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (present({i, j, k})) all.push_back({i, j, k});
  std::vector<int> depth(static_cast<std::size_t>(n) * n * n, -1);
  std::queue<std::array<int, 3>> queue;
  for (const auto& c : Holding(us, n))
    if (present(c)) depth[index(c)] = 0, queue.push(c);
  const auto gap = [&](const std::array<int, 3>& a, const std::array<int, 3>& b, int axis) {
    return std::max(0, std::abs(a[axis] - b[axis]) - 1) * side;
  };
  const auto king = [](const std::array<int, 3>& a, const std::array<int, 3>& b) {
    return std::abs(a[0] - b[0]) <= 1 && std::abs(a[1] - b[1]) <= 1 && std::abs(a[2] - b[2]) <= 1;
  };
  if (chebyshev) {
    while (!queue.empty()) {
      const auto c = queue.front();
      queue.pop();
      for (const auto& d : all)
        if (depth[index(d)] < 0 && king(c, d)) depth[index(d)] = depth[index(c)] + 1, queue.push(d);
    }
  } else {
    const int king_steps = static_cast<int>(std::ceil(hop / side)) + 2;
    for (int layer = 1;; ++layer) {
      // King distance from layer - 1 through present cells, up to king_steps.
      std::vector<int> walk(depth.size(), -1);
      std::queue<std::array<int, 3>> frontier;
      for (const auto& c : all)
        if (depth[index(c)] == layer - 1) walk[index(c)] = 0, frontier.push(c);
      while (!frontier.empty()) {
        const auto c = frontier.front();
        frontier.pop();
        if (walk[index(c)] == king_steps) continue;
        for (const auto& d : all)
          if (walk[index(d)] < 0 && king(c, d))
            walk[index(d)] = walk[index(c)] + 1, frontier.push(d);
      }
      bool any = false;
      for (const auto& d : all) {
        if (depth[index(d)] >= 0 || walk[index(d)] < 0) continue;
        for (const auto& c : all) {
          if (depth[index(c)] != layer - 1) continue;
          const double g0 = gap(c, d, 0), g1 = gap(c, d, 1), g2 = gap(c, d, 2);
          if (std::sqrt(g0 * g0 + g1 * g1 + g2 * g2) <= hop) {
            depth[index(d)] = layer, any = true;
            break;
          }
        }
      }
      if (!any) break;
    }
  }
  // The last piece too: its king walk from the end (the layers' rule, for the L_2 bound).
  std::vector<int> from_end(depth.size(), chebyshev ? 0 : -1);
  if (!chebyshev) {
    const int king_steps = static_cast<int>(std::ceil(hop / side)) + 2;
    std::queue<std::array<int, 3>> frontier;
    for (const auto& c : Holding(ue, n))
      if (present(c)) from_end[index(c)] = 0, frontier.push(c);
    while (!frontier.empty()) {
      const auto c = frontier.front();
      frontier.pop();
      if (from_end[index(c)] == king_steps) continue;
      for (const auto& d : all)
        if (from_end[index(d)] < 0 && king(c, d))
          from_end[index(d)] = from_end[index(c)] + 1, frontier.push(d);
    }
  }
  const double step = chebyshev ? side : hop;
  double best = kInf;
  for (const auto& c : all) {
    if (depth[index(c)] < 0 || from_end[index(c)] < 0) continue;
    double distance = 0.0, squares = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double out = std::max({0.0, c[axis] - ue[axis], ue[axis] - (c[axis] + 1.0)}) * side;
      distance = std::max(distance, out);
      squares += out * out;
    }
    if (!chebyshev) distance = std::sqrt(squares);
    if (distance <= step) best = std::min(best, step * depth[index(c)] + distance);
  }
  if (!chebyshev && std::isfinite(best)) {
    double straight = 0.0;
    for (int axis = 0; axis < 3; ++axis)
      straight += (end[axis] - start[axis]) * (end[axis] - start[axis]);
    best = std::max(best, std::sqrt(straight));
  }
  return best;
}

TEST(GeodesicBound, TheKingWalkMatchesABruteForceSearch) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const CellGrid<3> grid = BoxedGrid(7, {{3, 4, 0, 6, 0, 7}}, 1.0, 0.15, seed);
    const Point start{0.5, 0.5, 3.25}, end{6.5, 1.75, 3.0};
    for (int sub : {1, 2}) {
      const double bound = ChebyshevPathBound(grid, start, end, sub, Never());
      EXPECT_DOUBLE_EQ(bound, BruteForceBound(grid, start, end, true, sub, 0.0))
          << "seed " << seed << " sub " << sub;
    }
  }
}

TEST(GeodesicBound, TheHopLayersMatchABruteForceSearch) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const CellGrid<3> grid = BoxedGrid(8, {{3, 5, 0, 7, 0, 8}}, 2.0, 0.1, seed);
    const Point start{1.0, 1.0, 8.5}, end{15.0, 3.5, 8.0};
    for (int sub : {1, 2})
      for (double hop : {2.0, 3.3, 5.0, 7.9}) {
        EXPECT_DOUBLE_EQ(EuclideanPathBound(grid, start, end, hop, sub, Never()),
                         BruteForceBound(grid, start, end, false, sub, hop))
            << "seed " << seed << " sub " << sub << " hop " << hop;
      }
  }
}

// The least L_inf- or L_2-length over polylines whose vertices lie on the lattice
// {(i + 1/2) step} (plus the ends), each segment accepted by the task's own SegmentInside,
// over 124 directions up to 2 steps: a real feasible path, which no bound may beat.
double LatticePathLength(const GridTrajectoryProblem<3>& task, double step, bool chebyshev) {
  const int size = task.workspace().size()[0];
  const int count = static_cast<int>(std::floor(size / step));
  const auto at = [&](int i, int j, int k) {
    return Point{(i + 0.5) * step, (j + 0.5) * step, (k + 0.5) * step};
  };
  const auto length = [&](const Point& a, const Point& b) {
    double m = 0.0, q = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      m = std::max(m, std::abs(b[axis] - a[axis]));
      q += (b[axis] - a[axis]) * (b[axis] - a[axis]);
    }
    return chebyshev ? m : std::sqrt(q);
  };
  const Point start{task.start()[0], task.start()[1], task.start()[2]};
  const Point end{task.end()[0], task.end()[1], task.end()[2]};
  const std::size_t m = static_cast<std::size_t>(count) * count * count;
  std::vector<double> best(m, kInf);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t v = 0; v < m; ++v) {
    const Point p = at(static_cast<int>(v % count), static_cast<int>(v / count % count),
                       static_cast<int>(v / count / count));
    if (task.SegmentInside(start, p)) best[v] = length(start, p), queue.push({best[v], v});
  }
  double shortest = task.SegmentInside(start, end) ? length(start, end) : kInf;
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > best[v] || d >= shortest) continue;
    const int i = static_cast<int>(v % count), j = static_cast<int>(v / count % count),
              k = static_cast<int>(v / count / count);
    const Point p = at(i, j, k);
    if (task.SegmentInside(p, end)) shortest = std::min(shortest, d + length(p, end));
    for (int dk = -2; dk <= 2; ++dk)
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const int a = i + di, b = j + dj, c = k + dk;
          if ((!di && !dj && !dk) || a < 0 || b < 0 || c < 0 || a >= count || b >= count ||
              c >= count)
            continue;
          const std::size_t u = (static_cast<std::size_t>(c) * count + b) * count + a;
          const Point q = at(a, b, c);
          const double value = d + length(p, q);
          if (value < best[u] && task.SegmentInside(p, q)) best[u] = value, queue.push({value, u});
        }
  }
  return shortest;
}

std::unique_ptr<GridTrajectoryProblem<3>> MakeTask(CellGrid<3> grid, const Point& start,
                                                   const Point& end) {
  const double size = grid.size()[0] * grid.resolution()[0];
  Bounds bounds{std::vector<double>(3, 0.0), std::vector<double>(3, size)};
  return std::make_unique<GridTrajectoryProblem<3>>("box3d", std::move(grid), start, end, 1,
                                                    CostWeights{}, bounds, "u");
}

// Sound (no feasible path is shorter) and tight around obstacles: a cube in the way, and two
// staggered walls one cell thick. The L_inf geodesics, by hand: around the cube's edge,
// (1.5, 6) -> (4, 3) -> (8, 3) -> (10.5, 6) in (x, y), 3 + 4 + 3 = 10; between the walls,
// (1.5, 1.5) -> (3, 6) -> (4, 6) -> (6, 4) -> (7, 4) -> (8.5, 8.5), 4.5 + 1 + 2 + 1 + 4.5 = 13
// (infima: a path in X may not touch the blocked cells).
TEST(GeodesicBound, NoFeasiblePathIsShorterAndTheBoundsAreClose) {
  struct Case {
    int size;
    std::vector<Box3> blocked;
    Point start, end;
    double chebyshev_geodesic;
    bool thin;  // walls thinner than the hops, which leap over them
  };
  const std::vector<Case> cases = {
      {12, {{4, 8, 3, 9, 3, 9}}, {1.5, 6.0, 6.0}, {10.5, 6.0, 6.0}, 10.0, false},
      {10,
       {{3, 4, 0, 6, 0, 10}, {6, 7, 4, 10, 0, 10}},
       {1.5, 1.5, 5.0},
       {8.5, 8.5, 5.0},
       13.0,
       true},
  };
  for (const Case& c : cases) {
    const auto task = MakeTask(BoxedGrid(c.size, c.blocked), c.start, c.end);
    ASSERT_FALSE(task->SegmentInside(c.start, c.end));
    const double chebyshev = ChebyshevPathBound(task->workspace(), c.start, c.end, 2, Never());
    double euclidean = 0.0;
    for (double hop : {1.5, 2.0, 2.5, 3.0, 4.0}) {
      euclidean = std::max(euclidean,
                           EuclideanPathBound(task->workspace(), c.start, c.end, hop, 4, Never()));
    }
    const double path_chebyshev = LatticePathLength(*task, 0.5, true);
    const double path_euclidean = LatticePathLength(*task, 0.5, false);
    EXPECT_LE(chebyshev, path_chebyshev);
    EXPECT_LE(euclidean, path_euclidean);
    double straight_chebyshev = 0.0, straight_euclidean = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double d = c.end[axis] - c.start[axis];
      straight_chebyshev = std::max(straight_chebyshev, std::abs(d));
      straight_euclidean += d * d;
    }
    straight_euclidean = std::sqrt(straight_euclidean);
    // Within a sub-cell (h = 1/2) of the geodesic, and (thick obstacles) well above the
    // straight line.
    EXPECT_LE(chebyshev, c.chebyshev_geodesic);
    EXPECT_GE(chebyshev, c.chebyshev_geodesic - 0.5);
    EXPECT_GT(chebyshev, straight_chebyshev);
    EXPECT_GE(euclidean, straight_euclidean);
    if (!c.thin) {
      EXPECT_GT(euclidean, 0.8 * path_euclidean);
    }
  }
}

TEST(GeodesicBound, RandomFeasiblePolylinesAreNotShorter) {
  const auto task = MakeTask(BoxedGrid(10, {{3, 7, 2, 8, 0, 7}}), {1.5, 5.0, 3.0}, {8.5, 5.0, 3.0});
  const Point start{1.5, 5.0, 3.0}, end{8.5, 5.0, 3.0};
  const double chebyshev = ChebyshevPathBound(task->workspace(), start, end, 2, Never());
  const double euclidean = EuclideanPathBound(task->workspace(), start, end, 2.5, 4, Never());
  Rng rng(3);
  int feasible = 0;
  for (int trial = 0; trial < 200000 && feasible < 2000; ++trial) {
    // Two or three random vertices, the middle one often high above the block.
    std::vector<Point> path = {start};
    const int vertices = 2 + static_cast<int>(rng.UniformInt(2));
    for (int v = 0; v < vertices; ++v)
      path.push_back({rng.Uniform(0.0, 10.0), rng.Uniform(0.0, 10.0), rng.Uniform(0.0, 10.0)});
    path.push_back(end);
    bool inside = true;
    double m = 0.0, q = 0.0;
    for (std::size_t i = 0; i + 1 < path.size() && inside; ++i) {
      inside = task->SegmentInside(path[i], path[i + 1]);
      double seg_m = 0.0, seg_q = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double d = path[i + 1][axis] - path[i][axis];
        seg_m = std::max(seg_m, std::abs(d));
        seg_q += d * d;
      }
      m += seg_m;
      q += std::sqrt(seg_q);
    }
    if (!inside) continue;
    ++feasible;
    ASSERT_GE(m, chebyshev) << "trial " << trial;
    ASSERT_GE(q, euclidean) << "trial " << trial;
  }
  EXPECT_GE(feasible, 2000);
}

// Every cell that holds a point of a feasible polyline at most `length` long in L_inf is in
// the corridor, and the corridor is a real crop. The L_inf geodesics pass the block's side
// edges, (1.5, 5, 3) -> (3, 2, 3) -> (7, 2, 3) -> (8.5, 5, 3) or the same at y = 8, 3 + 4 + 3
// = 10 (an infimum); the polylines are drawn near them.
TEST(GeodesicBound, TheCorridorHoldsEveryShortFeasiblePolyline) {
  const auto task = MakeTask(BoxedGrid(10, {{3, 7, 2, 8, 0, 7}}), {1.5, 5.0, 3.0}, {8.5, 5.0, 3.0});
  const Point start{1.5, 5.0, 3.0}, end{8.5, 5.0, 3.0};
  const CellGrid<3>& grid = task->workspace();
  const double length = 10.8;
  for (int sub : {2, 3, 4}) {
    const CellGrid<3> corridor = ChebyshevCorridor(grid, start, end, length, sub, Never());
    EXPECT_LT(corridor.Count(), grid.Count()) << "subdivision " << sub;
    // Over the top of the block a path is at least 6.5 + 6.5 = 13 long: not in the corridor
    // once its slack (four sub-cell sides, and a cell's spread of depths) is small enough.
    Cell<3> top;
    bool in_box = true;
    for (int axis = 0; axis < 3; ++axis) {
      top[axis] = static_cast<int>(std::floor(corridor.ToGrid(axis, axis == 2 ? 9.5 : 5.5)));
      in_box = in_box && top[axis] >= 0 && top[axis] < corridor.size()[axis];
    }
    if (sub == 4) EXPECT_FALSE(in_box && corridor.Contains(top));
    Rng rng(5);
    int short_paths = 0;
    for (int trial = 0; trial < 20000 && short_paths < 300; ++trial) {
      const double side = rng.UniformInt(2) == 0 ? -1.0 : 1.0;  // past y = 2 or y = 8
      const double y = side < 0 ? 2.0 : 8.0;
      const auto near = [&](double x, double z) {
        return Point{x + rng.Uniform(-0.8, 0.8), y + side * rng.Uniform(0.0, 0.8),
                     z + rng.Uniform(-0.8, 0.8)};
      };
      const std::vector<Point> path = {start, near(3.0, 3.0), near(7.0, 3.0), end};
      bool inside = true;
      double m = 0.0;
      for (std::size_t i = 0; i + 1 < path.size() && inside; ++i) {
        inside = task->SegmentInside(path[i], path[i + 1]);
        double seg = 0.0;
        for (int axis = 0; axis < 3; ++axis)
          seg = std::max(seg, std::abs(path[i + 1][axis] - path[i][axis]));
        m += seg;
      }
      if (!inside || m > length) continue;
      ++short_paths;
      for (std::size_t i = 0; i + 1 < path.size(); ++i)
        for (int t = 0; t <= 64; ++t) {
          Point p, u;
          for (int axis = 0; axis < 3; ++axis) {
            p[axis] = path[i][axis] + (path[i + 1][axis] - path[i][axis]) * t / 64.0;
            u[axis] = corridor.ToGrid(axis, p[axis]);
          }
          // Strictly inside the corridor's box (a cell outside it is not kept), and every
          // cell holding the point kept.
          for (int axis = 0; axis < 3; ++axis)
            ASSERT_TRUE(u[axis] > 0.0 && u[axis] < corridor.size()[axis])
                << "subdivision " << sub << ", trial " << trial;
          for (const auto& c : Holding(u, std::numeric_limits<int>::max())) {
            ASSERT_TRUE(corridor.Contains(Cell<3>{c[0], c[1], c[2]}))
                << "subdivision " << sub << ", trial " << trial << ", point (" << p[0] << ", "
                << p[1] << ", " << p[2] << ")";
          }
        }
    }
    EXPECT_GE(short_paths, 300) << "subdivision " << sub;
  }
  // No length limit: the grid itself.
  EXPECT_EQ(ChebyshevCorridor(grid, start, end, kInf, 2, Never()).Count(), grid.Count());
}

// Every cell holding a point p with |p - start| + |p - end| <= length is kept, and a thin
// ellipsoid keeps little more than the cells along its axis.
TEST(GeodesicBound, TheEllipsoidHoldsEveryShortPathsPoints) {
  const CellGrid<3> grid = BoxedGrid(20, {{8, 12, 8, 12, 0, 20}}, 0.5);
  const Point start{1.3, 2.1, 1.7}, end{8.6, 7.9, 8.2};
  double straight = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    straight += (end[axis] - start[axis]) * (end[axis] - start[axis]);
  straight = std::sqrt(straight);
  Rng rng(11);
  for (double extra : {0.01, 0.5, 3.0}) {
    const double length = straight + extra;
    const CellGrid<3> kept = EllipsoidCells(grid, start, end, length);
    int inside = 0;
    for (int trial = 0; trial < 200000; ++trial) {
      // Points near the segment, most of them inside the ellipsoid.
      const double t = rng.Uniform();
      Point p;
      double sum = 0.0, to_start = 0.0, to_end = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        p[axis] = start[axis] + t * (end[axis] - start[axis]) + rng.Uniform(-1.0, 1.0) * extra;
        to_start += (p[axis] - start[axis]) * (p[axis] - start[axis]);
        to_end += (p[axis] - end[axis]) * (p[axis] - end[axis]);
      }
      sum = std::sqrt(to_start) + std::sqrt(to_end);
      if (sum > length) continue;
      ++inside;
      Point u;
      for (int axis = 0; axis < 3; ++axis) u[axis] = kept.ToGrid(axis, p[axis]);
      for (const auto& c : Holding(u, std::numeric_limits<int>::max())) {
        bool in_box = true;
        for (int axis = 0; axis < 3; ++axis) in_box = in_box && c[axis] < kept.size()[axis];
        // A cell of the grid that holds p (a workspace cell) is in the crop.
        Cell<3> source;
        for (int axis = 0; axis < 3; ++axis)
          source[axis] =
              static_cast<int>(std::floor(grid.ToGrid(axis, kept.CellCentre(axis, c[axis]))));
        if (!grid.Contains(source)) continue;
        ASSERT_TRUE(in_box && kept.Contains(Cell<3>{c[0], c[1], c[2]}))
            << "extra " << extra << ", point (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
      }
    }
    EXPECT_GE(inside, 1000) << "extra " << extra;
    if (extra == 0.01) {
      // The segment is about 12 long, 24 cells of side 0.5: a tube a cell or two wide.
      EXPECT_LT(kept.Count(), 24 * 12) << kept.Count();
    }
  }
}

TEST(GeodesicBound, FreeSpaceGivesTheStraightLineWithinASubCell) {
  const CellGrid<3> grid = BoxedGrid(9, {});
  const Point start{0.7, 1.2, 4.0}, end{8.1, 5.5, 2.25};
  for (int sub : {1, 2, 3}) {
    const double bound = ChebyshevPathBound(grid, start, end, sub, Never());
    EXPECT_LE(bound, 7.4 + 1e-12);
    EXPECT_GE(bound, 7.4 - 1.0 / sub - 1e-12);
  }
  const double straight = std::sqrt(7.4 * 7.4 + 4.3 * 4.3 + 1.75 * 1.75);
  EXPECT_DOUBLE_EQ(EuclideanPathBound(grid, start, end, 2.0, 1, Never()), straight);
}

TEST(GeodesicBound, AWallWithoutAGapIsInfinite) {
  const CellGrid<3> grid = BoxedGrid(8, {{3, 5, 0, 8, 0, 8}});
  const Point start{1.5, 4.0, 4.0}, end{6.5, 4.0, 4.0};
  EXPECT_EQ(ChebyshevPathBound(grid, start, end, 2, Never()), kInf);
  // No hop leaps over it, however long: the king walk of each hop goes round, and there is no
  // way round.
  for (double hop : {1.5, 2.0, 5.0})
    EXPECT_EQ(EuclideanPathBound(grid, start, end, hop, 1, Never()), kInf);
}

// Past the deadline the walks stop after their first layer, with the weaker bound that the
// completed layers prove: at most the full bound, and no less than what layer 0 proves.
TEST(GeodesicBound, APassedDeadlineGivesAWeakerBound) {
  const CellGrid<3> grid = BoxedGrid(12, {{4, 8, 3, 9, 3, 9}});
  const Point start{1.5, 6.0, 6.0}, end{10.5, 6.0, 6.0};
  const auto past = GeodesicClock::now() - std::chrono::seconds(1);
  EXPECT_DOUBLE_EQ(ChebyshevPathBound(grid, start, end, 2, past), 0.5);  // h * 1
  EXPECT_LT(ChebyshevPathBound(grid, start, end, 2, past),
            ChebyshevPathBound(grid, start, end, 2, Never()));
  EXPECT_DOUBLE_EQ(EuclideanPathBound(grid, start, end, 2.0, 1, past), 9.0);  // the straight line
}

TEST(GeodesicBound, UnequalResolutionsFallBackToTheStraightLineForL2) {
  CellGrid<3> grid({6, 6, 6}, {0.0, 0.0, 0.0}, {1.0, 2.0, 1.0});
  grid.Fill([](const Cell<3>& c) { return c[0] != 3 || c[1] > 3; }, 1);
  const Point start{0.5, 1.0, 3.0}, end{5.5, 1.0, 3.0};
  EXPECT_DOUBLE_EQ(EuclideanPathBound(grid, start, end, 2.0, 1, Never()), 5.0);
  // The Chebyshev walk works on any resolution (h = the least sub-cell side): the wall at
  // x = 3 sends the path up past y = 8.
  EXPECT_GT(ChebyshevPathBound(grid, start, end, 1, Never()), 5.0);
}

}  // namespace
}  // namespace trajbench
