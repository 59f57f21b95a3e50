#include "trajbench/reference/solve3d.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/clearance.h"
#include "trajbench/problems/detail/segment_cells.h"
#include "trajbench/reference/geodesic3d.h"

namespace trajbench {
namespace {

using Point = std::array<double, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxFreeVertices = 8;
// Boxes are not split below this side, in cells.
constexpr double kSmallestBox = 1.0 / 64.0;
// The finest sub-cells of the blocked test (2): 2^-6 of a cell.
constexpr int kDeepestLevel = 6;
// The UB's polish: the best DP paths polished, and the kicks per path.
constexpr int kPolishedPaths = 8;
constexpr int kKicks = 40;

using Clock = CpuClock;  // the time limit is CPU time (clock.h)

// Eq. (3)'s norm of a real-coordinate difference.
double Norm(const Point& d, double epsilon) {
  double chebyshev = 0.0, squares = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    chebyshev = std::max(chebyshev, std::abs(d[axis]));
    squares += d[axis] * d[axis];
  }
  return chebyshev + epsilon * std::sqrt(squares);
}

// What both bounds need of the task: its grid, its norm, its clearances.
class Geometry {
 public:
  explicit Geometry(const GridTrajectoryProblem<3>& problem)
      : problem_(problem),
        grid_(problem.workspace()),
        epsilon_(problem.weights().epsilon),
        member_clearance_(grid_),
        blocked_clearance_(Complement(grid_)) {
    // Prefix sums of the workspace cells: members_[(i, j, k)] counts the cells below (i, j, k).
    const Cell<3> size = grid_.size();
    stride_ = {1, static_cast<std::size_t>(size[0]) + 1,
               (static_cast<std::size_t>(size[0]) + 1) * (static_cast<std::size_t>(size[1]) + 1)};
    members_.assign(stride_[2] * (static_cast<std::size_t>(size[2]) + 1), 0);
    for (int k = 0; k < size[2]; ++k)
      for (int j = 0; j < size[1]; ++j)
        for (int i = 0; i < size[0]; ++i) {
          const std::size_t at = Index(i + 1, j + 1, k + 1);
          members_[at] = (grid_.Contains(Cell<3>{i, j, k}) ? 1 : 0) + members_[at - stride_[0]] +
                         members_[at - stride_[1]] + members_[at - stride_[2]] -
                         members_[at - stride_[0] - stride_[1]] -
                         members_[at - stride_[0] - stride_[2]] -
                         members_[at - stride_[1] - stride_[2]] +
                         members_[at - stride_[0] - stride_[1] - stride_[2]];
        }
    for (int axis = 0; axis < 3; ++axis) {
      start_[axis] = grid_.ToGrid(axis, problem.start()[static_cast<std::size_t>(axis)]);
      end_[axis] = grid_.ToGrid(axis, problem.end()[static_cast<std::size_t>(axis)]);
    }
  }

  const GridTrajectoryProblem<3>& problem() const { return problem_; }
  const CellGrid<3>& grid() const { return grid_; }
  double epsilon() const { return epsilon_; }
  const Point& start() const { return start_; }  // grid coordinates
  const Point& end() const { return end_; }

  // N of a grid-coordinate difference, in real units.
  double GridNorm(const Point& d) const {
    Point real;
    for (int axis = 0; axis < 3; ++axis) real[axis] = d[axis] * grid_.resolution()[axis];
    return Norm(real, epsilon_);
  }
  Point ToReal(const Point& u) const {
    Point q;
    for (int axis = 0; axis < 3; ++axis) q[axis] = grid_.FromGrid(axis, u[axis]);
    return q;
  }
  bool Member(int i, int j, int k) const { return grid_.Contains(Cell<3>{i, j, k}); }

  // Workspace cells with indices in [first, last] per axis (clamped to the grid).
  std::int64_t MembersIn(Cell<3> first, Cell<3> last) const {
    const Cell<3> size = grid_.size();
    for (int axis = 0; axis < 3; ++axis) {
      first[axis] = std::max(first[axis], 0);
      last[axis] = std::min(last[axis], size[axis] - 1);
      if (last[axis] < first[axis]) return 0;
    }
    const int x0 = first[0], y0 = first[1], z0 = first[2];
    const int x1 = last[0] + 1, y1 = last[1] + 1, z1 = last[2] + 1;
    return std::int64_t{members_[Index(x1, y1, z1)]} - members_[Index(x0, y1, z1)] -
           members_[Index(x1, y0, z1)] - members_[Index(x1, y1, z0)] + members_[Index(x0, y0, z1)] +
           members_[Index(x0, y1, z0)] + members_[Index(x1, y0, z0)] - members_[Index(x0, y0, z0)];
  }

  // The header's test (3): true when, at some sampled parameter t, every cell of the swept
  // box (1 - t) A + t B's index range is blocked. Boxes in grid coordinates.
  bool SweptBoxBlocked(const Point& a_lo, const Point& a_hi, const Point& b_lo,
                       const Point& b_hi) const {
    double travel = 0.0;
    for (int axis = 0; axis < 3; ++axis)
      travel = std::max(travel, std::abs(b_lo[axis] + b_hi[axis] - a_lo[axis] - a_hi[axis]) / 2);
    const int samples = std::min(1024, static_cast<int>(std::ceil(travel / 0.5)) + 1);
    for (int s = 1; s <= samples; ++s) {
      const double t = static_cast<double>(s) / static_cast<double>(samples + 1);
      Cell<3> first, last;
      for (int axis = 0; axis < 3; ++axis) {
        // Widened by a hair for the rounding of t's interpolation (a larger box only makes
        // the test more conservative) and so that no side is empty.
        const double lo = (1 - t) * a_lo[axis] + t * b_lo[axis] - 1e-9;
        const double hi = (1 - t) * a_hi[axis] + t * b_hi[axis] + 1e-9;
        first[axis] = FloorToInt(lo);
        last[axis] = static_cast<int>(std::ceil(hi)) - 1;
      }
      if (MembersIn(first, last) == 0) return true;
    }
    return false;
  }

  // True when the header's test (2) proves that no segment between boxes of half-size <= R
  // centred at a and b (grid coordinates) is feasible.
  bool CertainlyBlocked(const Point& a, const Point& b, double radius) const {
    if (radius <= 0.5) {
      // Sub-cells of side 2^-level >= radius: coordinates scaled by 2^level.
      int level = 1;
      while (level < kDeepestLevel && std::ldexp(1.0, -(level + 1)) >= radius) ++level;
      const double scale = std::ldexp(1.0, level);
      const Point as{scale * a[0], scale * a[1], scale * a[2]};
      const Point bs{scale * b[0], scale * b[1], scale * b[2]};
      return !WalkSegment<3>(as, bs, [&](const Cell<3>& sub) { return SubProbe(sub, level); });
    }
    const int need = static_cast<int>(std::ceil(radius));
    return !WalkSegment<3>(a, b, [&](const Cell<3>& cell) { return CellProbe(cell, need); });
  }

 private:
  static CellGrid<3> Complement(const CellGrid<3>& grid) {
    CellGrid<3> blocked(grid.size(), grid.offset(), grid.resolution());
    blocked.Fill([&](const Cell<3>& cell) { return !grid.Contains(cell); }, 1);
    return blocked;
  }

  // WalkSegment's probe over whole cells: -1 at a cell whose open `need`-neighbourhood is all
  // blocked (cells within Chebyshev distance need); a workspace cell with clearance rho
  // promises rho + need (every cell that near has a workspace cell within need of it).
  int CellProbe(const Cell<3>& cell, int need) const {
    const int rho = member_clearance_.Radius(cell);
    if (rho >= 0) return std::min(rho + need, 1 << 20);
    if (!grid_.InRange(cell)) return 0;  // (outside the box: no certificate, no promise)
    return blocked_clearance_.Radius(cell) >= need ? -1 : 0;
  }

  // Over sub-cells of side 2^-level >= R: the sub-cell s (per axis) lies in cell
  // floor(s / 2^level), and its open R-neighbourhood meets that cell only, or also the one
  // below (s first in its cell) or above (s last). A workspace cell with clearance rho
  // promises 2^level rho sub-cells (their own cells lie within rho of it).
  int SubProbe(const Cell<3>& sub, int level) const {
    const int per_cell = 1 << level;
    Cell<3> cell, other;
    for (int axis = 0; axis < 3; ++axis) {
      cell[axis] = sub[axis] >= 0 ? sub[axis] / per_cell : -((per_cell - 1 - sub[axis]) / per_cell);
      const int within = sub[axis] - per_cell * cell[axis];
      other[axis] =
          within == 0 ? cell[axis] - 1 : (within == per_cell - 1 ? cell[axis] + 1 : cell[axis]);
    }
    const int rho = member_clearance_.Radius(cell);
    if (rho >= 0) return std::min(rho << level, 1 << 20);
    if (!grid_.InRange(cell)) return 0;
    for (unsigned subset = 1; subset < 8; ++subset) {
      Cell<3> around = cell;
      for (int axis = 0; axis < 3; ++axis)
        if ((subset >> axis) & 1u) around[axis] = other[axis];
      if (grid_.Contains(around)) return 0;
    }
    return -1;
  }

  const GridTrajectoryProblem<3>& problem_;
  const CellGrid<3>& grid_;
  double epsilon_;
  Point start_{}, end_{};
  std::size_t Index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) * stride_[0] + static_cast<std::size_t>(j) * stride_[1] +
           static_cast<std::size_t>(k) * stride_[2];
  }

  ClearanceGrid<3> member_clearance_;
  ClearanceGrid<3> blocked_clearance_;
  std::array<std::size_t, 3> stride_{};
  std::vector<std::int32_t> members_;  // prefix sums, (size + 1)^3
};

// ---------------------------------------------------------------------------------------------
// Upper bound.

struct Candidates {
  std::vector<Point> points;  // real coordinates; [0] = start, [1] = end
};

// Cell centres of workspace cells next to a blocked one, one per bucket of `spacing` cells
// (the closest to the bucket's centre), and of other workspace cells, one per bucket of
// 2 * spacing.
Candidates MakeCandidates(const Geometry& geometry, int spacing) {
  const CellGrid<3>& grid = geometry.grid();
  const Cell<3> size = grid.size();
  Candidates candidates;
  candidates.points.push_back(geometry.ToReal(geometry.start()));
  candidates.points.push_back(geometry.ToReal(geometry.end()));
  for (int pass = 0; pass < 2; ++pass) {
    const int bucket = pass == 0 ? spacing : 2 * spacing;
    const auto buckets = [&](int axis) { return (size[axis] + bucket - 1) / bucket; };
    for (int bk = 0; bk < buckets(2); ++bk)
      for (int bj = 0; bj < buckets(1); ++bj)
        for (int bi = 0; bi < buckets(0); ++bi) {
          double best_distance = kInf;
          Cell<3> best{};
          const double ci = (bi + 0.5) * bucket, cj = (bj + 0.5) * bucket, ck = (bk + 0.5) * bucket;
          for (int k = bk * bucket; k < std::min(size[2], (bk + 1) * bucket); ++k)
            for (int j = bj * bucket; j < std::min(size[1], (bj + 1) * bucket); ++j)
              for (int i = bi * bucket; i < std::min(size[0], (bi + 1) * bucket); ++i) {
                if (!geometry.Member(i, j, k)) continue;
                bool boundary = false;
                for (int dk = -1; dk <= 1 && !boundary; ++dk)
                  for (int dj = -1; dj <= 1 && !boundary; ++dj)
                    for (int di = -1; di <= 1 && !boundary; ++di)
                      boundary = !geometry.Member(i + di, j + dj, k + dk);
                if (boundary != (pass == 0)) continue;
                const double distance =
                    std::abs(i + 0.5 - ci) + std::abs(j + 0.5 - cj) + std::abs(k + 0.5 - ck);
                if (distance < best_distance) best_distance = distance, best = {i, j, k};
              }
          if (best_distance < kInf) {
            candidates.points.push_back(
                geometry.ToReal({best[0] + 0.5, best[1] + 0.5, best[2] + 0.5}));
          }
        }
  }
  return candidates;
}

std::vector<double> VertexVector(const std::vector<Point>& vertices) {
  std::vector<double> x;
  for (const Point& v : vertices) x.insert(x.end(), v.begin(), v.end());
  return x;
}

// The (n + 1)-hop DP over the candidates: the best `keep` paths, each with a different last
// vertex, as vertex lists (n points, a stay repeated), feasible by construction. Visibility is
// tested lazily, only for a pair that would improve a DP value (u in increasing d_{j-1}[u]),
// and remembered; past the deadline an untested pair counts as invisible, which only removes
// edges, so every path returned is still feasible.
std::vector<std::vector<Point>> CandidatePaths(const Geometry& geometry, const Candidates& c, int n,
                                               int keep, int threads, Clock::time_point deadline) {
  const auto& problem = geometry.problem();
  const std::size_t m = c.points.size();
  // 0: not tested yet, 1: visible, 2: not (the task's SegmentInside), per ordered pair index.
  std::vector<std::atomic<std::uint8_t>> seen(m * m);
  const auto visible = [&](std::size_t a, std::size_t b) {
    if (a == b) return true;
    const std::size_t key = std::min(a, b) * m + std::max(a, b);
    std::uint8_t state = seen[key].load(std::memory_order_relaxed);
    if (state == 0) {
      if (Clock::now() > deadline) return false;
      state = problem.SegmentInside(c.points[a], c.points[b]) ? 1 : 2;
      seen[key].store(state, std::memory_order_relaxed);
    }
    return state == 1;
  };
  const double epsilon = geometry.epsilon();
  const auto cost = [&](std::size_t a, std::size_t b) {
    const Point& p = c.points[a];
    const Point& q = c.points[b];
    return Norm({q[0] - p[0], q[1] - p[1], q[2] - p[2]}, epsilon);
  };
  // d[j][v]: the cheapest j-hop path from the start (index 0) to v; parent for backtracking.
  std::vector<std::vector<double>> d(static_cast<std::size_t>(n + 1), std::vector<double>(m, kInf));
  std::vector<std::vector<std::size_t>> parent(static_cast<std::size_t>(n + 1),
                                               std::vector<std::size_t>(m, 0));
  d[0][0] = 0.0;
  for (int j = 1; j <= n; ++j) {
    auto& now = d[static_cast<std::size_t>(j)];
    const auto& before = d[static_cast<std::size_t>(j - 1)];
    std::vector<std::size_t> order;
    for (std::size_t u = 0; u < m; ++u)
      if (before[u] < kInf) order.push_back(u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return before[x] < before[y]; });
#pragma omp parallel for schedule(dynamic, 32) num_threads(threads)
    for (std::size_t v = 0; v < m; ++v) {
      double best = kInf;
      std::size_t from = 0;
      const bool late = v % 32 == 0 && Clock::now() > deadline;
      for (const std::size_t u : order) {
        if (late || before[u] >= best) break;
        const double value = before[u] + cost(u, v);
        if (value < best && visible(u, v)) best = value, from = u;
      }
      now[v] = best;
      parent[static_cast<std::size_t>(j)][v] = from;
    }
  }
  std::vector<std::pair<double, std::size_t>> finals;
  for (std::size_t v = 0; v < m; ++v) {
    const double value = d[static_cast<std::size_t>(n)][v] + cost(v, 1);
    if (value < kInf) finals.push_back({value, v});
  }
  std::sort(finals.begin(), finals.end());
  std::vector<std::vector<Point>> paths;
  for (const auto& [value, last] : finals) {
    if (static_cast<int>(paths.size()) >= keep) break;
    if (!visible(last, 1)) continue;
    std::vector<std::size_t> chain(static_cast<std::size_t>(n));
    std::size_t v = last;
    for (int j = n; j >= 1; --j) {
      chain[static_cast<std::size_t>(j - 1)] = v;
      v = parent[static_cast<std::size_t>(j)][v];
    }
    // Repeated vertices (stays) are spread along the next segment so the polish can move
    // them apart: the cost is additive along a straight line, so the value is unchanged
    // and the segment pieces stay feasible.
    std::vector<Point> vertices;
    std::size_t i = 0;
    std::vector<std::size_t> full = {0};
    full.insert(full.end(), chain.begin(), chain.end());
    full.push_back(1);
    while (i + 1 < full.size()) {
      std::size_t k = i + 1;
      while (k + 1 < full.size() && full[k] == full[i]) ++k;
      // full[i + 1 .. k - 1] equal full[i]; full[k] differs (or is the end).
      const Point& p = c.points[full[i]];
      const Point& q = c.points[full[k]];
      const std::size_t pieces = k - i;
      for (std::size_t s = 1; s < pieces; ++s) {
        const double t = static_cast<double>(s) / static_cast<double>(pieces);
        vertices.push_back(
            {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])});
      }
      if (k + 1 < full.size()) vertices.push_back(q);
      i = k;
    }
    vertices.resize(static_cast<std::size_t>(n), vertices.empty() ? c.points[0] : vertices.back());
    std::vector<double> x = VertexVector(vertices);
    if (problem.IsFeasible(x)) paths.push_back(vertices);
  }
  return paths;
}

// Pattern search on F' restricted to feasible points: each vertex (and each pair of
// neighbouring vertices together) along the 26 lattice directions, then seeded random
// directions; the step halves when nothing improves. F' of an infeasible point carries the
// p2 penalty, so a lower value is feasible unless p2 is tiny: IsFeasible checks anyway.
double PatternSearch(const GridTrajectoryProblem<3>& problem, std::vector<double>& x, double step,
                     double smallest_step, std::int64_t budget, Rng& rng,
                     Clock::time_point deadline) {
  double fx = problem.Evaluate(x);
  std::int64_t evaluations = 0;
  const std::size_t dimension = x.size();
  const std::size_t vertices = dimension / 3;
  std::vector<double> y(dimension);
  const auto try_move = [&](const std::vector<double>& candidate) {
    ++evaluations;
    const double fy = problem.Evaluate(candidate);
    if (fy < fx && problem.IsFeasible(candidate)) {
      x = candidate;
      fx = fy;
      return true;
    }
    return false;
  };
  while (step > smallest_step && evaluations < budget && Clock::now() < deadline) {
    bool improved = false;
    for (std::size_t first = 0; first < vertices; ++first) {
      for (std::size_t count = 1; count <= 2 && first + count <= vertices; ++count) {
        for (int direction = 0; direction < 27; ++direction) {
          if (direction == 13) continue;  // (0, 0, 0)
          const double d[3] = {double(direction % 3 - 1), double(direction / 3 % 3 - 1),
                               double(direction / 9 - 1)};
          for (int repeat = 0; repeat < 8; ++repeat) {  // keep going while it works
            y = x;
            for (std::size_t v = first; v < first + count; ++v)
              for (int axis = 0; axis < 3; ++axis)
                y[3 * v + static_cast<std::size_t>(axis)] += step * d[axis];
            if (!try_move(y)) break;
            improved = true;
          }
        }
      }
    }
    for (int trial = 0; trial < 12 * static_cast<int>(dimension); ++trial) {
      y = x;
      const bool one_vertex = trial % 3 != 0;
      const std::size_t vertex = static_cast<std::size_t>(rng.UniformInt(vertices));
      for (std::size_t k = 0; k < dimension; ++k) {
        if (one_vertex && k / 3 != vertex) continue;
        y[k] += step * rng.Normal();
      }
      if (try_move(y)) improved = true;
    }
    if (!improved) step *= 0.5;
  }
  return fx;
}

// The pattern search, then kicks: one vertex moved at random by a few cells and the search
// run again, kept when better (iterated local search).
double Polish(const GridTrajectoryProblem<3>& problem, std::vector<double>& x, double step,
              double smallest_step, int kicks, std::uint64_t seed, Clock::time_point deadline) {
  Rng rng(seed);
  double fx = PatternSearch(problem, x, step, smallest_step, 400000, rng, deadline);
  const std::size_t vertices = x.size() / 3;
  for (int kick = 0; kick < kicks && Clock::now() < deadline; ++kick) {
    std::vector<double> y = x;
    const std::size_t vertex = static_cast<std::size_t>(rng.UniformInt(vertices));
    const double size = step * (kick % 2 ? 0.25 : 1.0);
    for (int axis = 0; axis < 3; ++axis)
      y[3 * vertex + static_cast<std::size_t>(axis)] += size * rng.Normal();
    if (!problem.IsFeasible(y)) continue;
    const double fy = PatternSearch(problem, y, 0.25 * step, smallest_step, 100000, rng, deadline);
    if (fy < fx && problem.IsFeasible(y)) x = y, fx = fy;
  }
  return fx;
}

// ---------------------------------------------------------------------------------------------
// Lower bound.

struct Box {
  Point lo, hi;  // grid coordinates
  double Radius() const { return 0.5 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}); }
  Point Centre() const {
    return {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  }
};

// The box shrunk to the hull of the workspace cells that overlap it with positive volume;
// false when there are none.
bool Shrink(const Geometry& geometry, Box& box) {
  Cell<3> first, last;
  for (int axis = 0; axis < 3; ++axis) {
    first[axis] = FloorToInt(box.lo[axis]);
    last[axis] = static_cast<int>(std::ceil(box.hi[axis])) - 1;
    if (last[axis] < first[axis]) last[axis] = first[axis];
  }
  Cell<3> low{INT32_MAX, INT32_MAX, INT32_MAX}, high{INT32_MIN, INT32_MIN, INT32_MIN};
  bool any = false;
  for (int k = first[2]; k <= last[2]; ++k)
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i) {
        if (!geometry.Member(i, j, k)) continue;
        any = true;
        const Cell<3> cell{i, j, k};
        for (int axis = 0; axis < 3; ++axis) {
          low[axis] = std::min(low[axis], cell[axis]);
          high[axis] = std::max(high[axis], cell[axis]);
        }
      }
  if (!any) return false;
  for (int axis = 0; axis < 3; ++axis) {
    box.lo[axis] = std::max(box.lo[axis], static_cast<double>(low[axis]));
    box.hi[axis] = std::min(box.hi[axis], static_cast<double>(high[axis] + 1));
  }
  return true;
}

// w(A, B) of the header: +inf when test (2) proves every segment blocked.
double BoxWeight(const Geometry& geometry, const Box& a, const Box& b) {
  Point d;
  for (int axis = 0; axis < 3; ++axis) {
    const double low = b.lo[axis] - a.hi[axis], high = b.hi[axis] - a.lo[axis];
    d[axis] = low > 0.0 ? low : (high < 0.0 ? high : 0.0);
  }
  return geometry.GridNorm(d);
}

// The branch and bound of the header, with one box set per free vertex: set i covers (the
// part still possible of) X for vertex i, so each vertex's set shrinks around where that
// vertex can still be, and a DP layer i -> i + 1 pairs set i with set i + 1 only.
class BoxBranchAndBound {
 public:
  BoxBranchAndBound(const Geometry& geometry, int n, int threads, std::size_t budget)
      : geometry_(geometry), n_(n), threads_(threads), budget_(budget) {
    start_ = {geometry.start(), geometry.start()};
    end_ = {geometry.end(), geometry.end()};
    const Cell<3> size = geometry.grid().size();
    const int largest = std::max({size[0], size[1], size[2]});
    int side = 1;
    while (largest / side > 24) side *= 2;
    std::vector<Box> first;
    for (int k = 0; k < size[2]; k += side)
      for (int j = 0; j < size[1]; j += side)
        for (int i = 0; i < size[0]; i += side) {
          Box box{{double(i), double(j), double(k)},
                  {double(std::min(i + side, size[0])), double(std::min(j + side, size[1])),
                   double(std::min(k + side, size[2]))}};
          if (Shrink(geometry, box)) first.push_back(box);
        }
    sets_.assign(static_cast<std::size_t>(n), first);
  }

  std::size_t box_count() const {
    std::size_t count = 0;
    for (const auto& set : sets_) count += set.size();
    return count;
  }

  // One round: the capped DP; returns min(target, DP value), or std::nullopt when the
  // deadline cut the DP short (the boxes are then left as they were). Prunes and splits; sets
  // done() when nothing is left to split (the value reached target, or every live box is
  // smallest).
  std::optional<double> Round(double target, Clock::time_point deadline) {
    const auto count = [&](int i) { return sets_[static_cast<std::size_t>(i - 1)].size(); };
    // forward[i][B]: the cheapest relaxed cost start -> vertex i in B (B in set i);
    // backward[i][B]: vertex i in B -> end (i = 1..n; index 0 unused).
    std::vector<std::vector<double>> forward(static_cast<std::size_t>(n_ + 1));
    std::vector<std::vector<double>> backward(static_cast<std::size_t>(n_ + 1));
    for (int i = 1; i <= n_; ++i) {
      forward[static_cast<std::size_t>(i)].assign(count(i), target);
      backward[static_cast<std::size_t>(i)].assign(count(i), target);
    }
    const std::vector<Box>& first = sets_.front();
    const std::vector<Box>& last = sets_.back();
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads_)
    for (std::size_t b = 0; b < first.size(); ++b)
      forward[1][b] = std::min(target, Weight(start_, first[b]));
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads_)
    for (std::size_t b = 0; b < last.size(); ++b)
      backward[static_cast<std::size_t>(n_)][b] = std::min(target, Weight(last[b], end_));
    std::vector<std::vector<std::size_t>> argmin(static_cast<std::size_t>(n_ + 1));
    for (int i = 2; i <= n_; ++i) {
      if (!Layer(Set(i - 1), forward[static_cast<std::size_t>(i - 1)], Set(i),
                 forward[static_cast<std::size_t>(i)], target, deadline,
                 &argmin[static_cast<std::size_t>(i)]))
        return std::nullopt;
    }
    for (int i = n_ - 1; i >= 1; --i) {
      // backward[i][B] = min over C in set i + 1 of w(B, C) + backward[i + 1][C] (w symmetric).
      if (!Layer(Set(i + 1), backward[static_cast<std::size_t>(i + 1)], Set(i),
                 backward[static_cast<std::size_t>(i)], target, deadline))
        return std::nullopt;
    }
    double value = target;
    std::size_t best_last = last.size();
    for (std::size_t b = 0; b < last.size(); ++b) {
      const double through =
          forward[static_cast<std::size_t>(n_)][b] + backward[static_cast<std::size_t>(n_)][b];
      if (through < value) value = through, best_last = b;
    }
    // The DP's own box path (start, one box per vertex, end), kept for Describe.
    path_.clear();
    if (best_last < last.size()) {
      std::vector<Box> reversed = {end_};
      std::size_t b = best_last;
      for (int i = n_; i >= 1 && b < Set(i).size(); --i) {
        reversed.push_back(Set(i)[b]);
        b = i > 1 ? argmin[static_cast<std::size_t>(i)][b] : 0;
      }
      reversed.push_back(start_);
      if (static_cast<int>(reversed.size()) == n_ + 2)
        path_.assign(reversed.rbegin(), reversed.rend());
    }
    done_ = value >= target;
    if (done_) return target;
    bool split_any = false;
    for (int i = 1; i <= n_; ++i) {
      const auto& f = forward[static_cast<std::size_t>(i)];
      const auto& g = backward[static_cast<std::size_t>(i)];
      std::vector<double> through(f.size());
      for (std::size_t b = 0; b < f.size(); ++b) through[b] = f[b] + g[b];
      split_any =
          Refine(sets_[static_cast<std::size_t>(i - 1)], through, value, target) || split_any;
    }
    done_ = !split_any;
    return value;
  }

  bool done() const { return done_; }

  // The last complete round's box path below the target, hop by hop: the boxes (grid
  // coordinates, largest side), the weight w(A, B) and N between the boxes' centres (their
  // difference is the most the boxes' size can hide of that hop). Empty when none.
  std::string DescribePath() const {
    std::string text;
    double total = 0.0, centres = 0.0;
    for (std::size_t k = 0; k + 1 < path_.size(); ++k) {
      const Box& a = path_[k];
      const Box& b = path_[k + 1];
      const double w = Weight(a, b);
      const Point ca = a.Centre(), cb = b.Centre();
      const double c = geometry_.GridNorm({cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2]});
      total += w;
      centres += c;
      text += fmt::format(
          "  hop {}: [{:.3f}, {:.3f}, {:.3f}]..[{:.3f}, {:.3f}, {:.3f}] (side {:.4f}) -> "
          "[{:.3f}, {:.3f}, {:.3f}]..[{:.3f}, {:.3f}, {:.3f}] (side {:.4f}): w {:.4f}, N of the "
          "centres {:.4f}\n",
          k + 1, a.lo[0], a.lo[1], a.lo[2], a.hi[0], a.hi[1], a.hi[2], 2 * a.Radius(), b.lo[0],
          b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2], 2 * b.Radius(), w, c);
    }
    if (!path_.empty())
      text += fmt::format("  sum of w {:.4f}, of N of the centres {:.4f}\n", total, centres);
    return text;
  }

 private:
  const std::vector<Box>& Set(int i) const { return sets_[static_cast<std::size_t>(i - 1)]; }

  // Drops the boxes of one set whose through-value reached the target (no vertex of a
  // trajectory cheaper than it lies there), and splits the live ones best first: those below
  // the middle of [value, target] in increasing through-value (the DP's own path first), as
  // many as keep the set near the budget (the DP costs the product of neighbouring sets); the
  // set still grows by a third per round. True when some box was split.
  bool Refine(std::vector<Box>& boxes, const std::vector<double>& through, double value,
              double target) const {
    const std::size_t m = boxes.size();
    const double split_below = value + 0.5 * (target - value);
    std::vector<std::size_t> live;
    for (std::size_t b = 0; b < m; ++b)
      if (through[b] < target) live.push_back(b);
    std::vector<std::size_t> by_value = live;
    std::stable_sort(by_value.begin(), by_value.end(),
                     [&](std::size_t x, std::size_t y) { return through[x] < through[y]; });
    const std::size_t growth =
        std::max(budget_ > live.size() ? budget_ - live.size() : 0, live.size() / 3 + 64);
    std::vector<char> split(m, 0);
    std::size_t added = 0;
    for (const std::size_t b : by_value) {
      if (through[b] > split_below || added + 7 > growth) break;
      if (boxes[b].Radius() * 2 <= kSmallestBox) continue;
      split[b] = 1;
      added += 7;
    }
    std::vector<Box> next;
    bool split_any = false;
    for (const std::size_t b : live) {
      const Box& box = boxes[b];
      if (!split[b]) {
        next.push_back(box);
        continue;
      }
      split_any = true;
      const double longest = 2 * box.Radius();
      int splits[3];
      for (int axis = 0; axis < 3; ++axis)
        splits[axis] = box.hi[axis] - box.lo[axis] >= 0.5 * longest ? 2 : 1;
      for (int ck = 0; ck < splits[2]; ++ck)
        for (int cj = 0; cj < splits[1]; ++cj)
          for (int ci = 0; ci < splits[0]; ++ci) {
            const int index[3] = {ci, cj, ck};
            Box child = box;
            for (int axis = 0; axis < 3; ++axis) {
              if (splits[axis] == 1) continue;
              const double middle = 0.5 * (box.lo[axis] + box.hi[axis]);
              if (index[axis] == 0)
                child.hi[axis] = middle;
              else
                child.lo[axis] = middle;
            }
            if (Shrink(geometry_, child)) next.push_back(child);
          }
    }
    boxes = std::move(next);
    return split_any;
  }

  bool Blocked(const Box& a, const Box& b) const {
    return geometry_.CertainlyBlocked(a.Centre(), b.Centre(), std::max(a.Radius(), b.Radius())) ||
           geometry_.SweptBoxBlocked(a.lo, a.hi, b.lo, b.hi);
  }

  double Weight(const Box& a, const Box& b) const {
    if (Blocked(a, b)) return kInf;
    return BoxWeight(geometry_, a, b);
  }

  // after[B] = min(target, min_A before[A] + w(A, B)) for B in `to`, A in `from`: the pairs
  // in increasing before[A] + (box distance), so the first one not blocked is the minimum and
  // the (costly) blocked test runs only on the pairs below it. False when the deadline passed
  // before the layer was complete.
  bool Layer(const std::vector<Box>& from, const std::vector<double>& before,
             const std::vector<Box>& to, std::vector<double>& after, double target,
             Clock::time_point deadline, std::vector<std::size_t>* argmin = nullptr) const {
    if (argmin) argmin->assign(to.size(), from.size());
    std::atomic<bool> late{false};
    std::vector<std::size_t> live;
    for (std::size_t a = 0; a < from.size(); ++a)
      if (before[a] < target) live.push_back(a);
#pragma omp parallel num_threads(threads_)
    {
      std::vector<std::pair<double, std::size_t>> keys;
#pragma omp for schedule(dynamic, 16)
      for (std::size_t b = 0; b < to.size(); ++b) {
        if (late.load(std::memory_order_relaxed)) continue;
        if (b % 64 == 0 && Clock::now() > deadline) late.store(true, std::memory_order_relaxed);
        keys.clear();
        for (const std::size_t a : live) {
          const double key = before[a] + BoxWeight(geometry_, from[a], to[b]);
          if (key < target) keys.push_back({key, a});
        }
        const auto greater = [](const auto& x, const auto& y) { return x > y; };
        std::make_heap(keys.begin(), keys.end(), greater);
        double best = target;
        while (!keys.empty()) {
          std::pop_heap(keys.begin(), keys.end(), greater);
          const auto [key, a] = keys.back();
          keys.pop_back();
          if (!Blocked(from[a], to[b])) {
            best = key;
            if (argmin) (*argmin)[b] = a;
            break;
          }
        }
        after[b] = best;
      }
    }
    return !late.load();
  }

  const Geometry& geometry_;
  int n_;
  int threads_;
  std::size_t budget_;  // the box count each set aims to stay near
  Box start_, end_;
  std::vector<std::vector<Box>> sets_;  // sets_[i - 1]: the boxes of free vertex i
  bool done_ = false;
  std::vector<Box> path_;  // the last complete round's DP path, start to end
};

// The trade-off between the two lengths. A trajectory under the UB has L_2-length l in
// [euclidean, (UB - chebyshev) / epsilon]; cut that range into slices [a, b]: on a slice its
// L_inf-length is at least W(b), the walk's bound over the ellipsoid of L_2-length b (which holds
// every path that short), so F >= max(W(b), chebyshev) + epsilon a there, and LB = the least of
// these over the slices (or the UB, if that is lower). The slice of the lowest bound is split in
// two, a walk each, until the walks or the time run out. Raises bracket.lower_bound when higher.
template <typename Report>
void Tradeoff(const Geometry& geometry, const Reference3dSettings& settings, const Point& start,
              const Point& end, double chebyshev, double euclidean, Clock::time_point deadline,
              int threads, ReferenceBracket& bracket, const Report& report) {
  const double epsilon = geometry.epsilon();
  const double ub = bracket.upper_bound;
  if (settings.tradeoff_walks <= 0 || !std::isfinite(ub) || !(epsilon > 0.0) ||
      !std::isfinite(chebyshev) || !std::isfinite(euclidean))
    return;
  const double top = (ub - chebyshev) / epsilon;
  if (!(top > euclidean)) return;
  // W(b): the walk over the ellipsoid of L_2-length b, at about 4e8 sub-cells (the fine walk's).
  const auto walk = [&](double b) {
    const CellGrid<3> cells = EllipsoidCells(geometry.grid(), start, end, b * (1.0 + 1e-9));
    const double box = static_cast<double>(cells.size()[0]) * cells.size()[1] * cells.size()[2];
    const int subdivision = std::clamp(static_cast<int>(std::cbrt(4e8 / std::max(1.0, box))), 2, 8);
    return std::max(chebyshev,
                    ChebyshevPathBound(cells, start, end, subdivision, deadline, threads));
  };
  struct Slice {
    double a, b, w;  // L_2-lengths [a, b], W(b)
    double bound(double e) const { return w + e * a; }
  };
  std::vector<Slice> slices = {{euclidean, top, chebyshev}};
  int walks = 0;
  const auto lowest = [&] {
    return std::min_element(slices.begin(), slices.end(), [&](const Slice& x, const Slice& y) {
      return x.bound(epsilon) < y.bound(epsilon);
    });
  };
  while (walks < settings.tradeoff_walks && Clock::now() < deadline) {
    const auto it = lowest();
    const Slice slice = *it;
    if (slice.bound(epsilon) >= ub) break;
    const double middle = 0.5 * (slice.a + slice.b);
    const double w = walk(middle);
    if (Clock::now() > deadline) break;  // a cut walk: its value is a bound all the same
    if (settings.debug)
      settings.debug(fmt::format(
          "trade-off: L_inf walk {:.6f} over the ellipsoid of L_2-length {:.6f}\n", w, middle));
    ++walks;
    *it = {slice.a, middle, w};
    slices.push_back({middle, slice.b, slice.w});
    const double value = std::min(ub, lowest()->bound(epsilon)) * (1.0 - 1e-9);
    if (value > bracket.lower_bound) {
      bracket.lower_bound = value;
      bracket.lower_method = fmt::format(
          "any-path geodesic trade-off bound: over {} slices of the L_2-length in [{:.6f}, "
          "{:.6f}], the "
          "L_inf king walk over each slice's ellipsoid + {} x its shortest length",
          slices.size(), euclidean, top, epsilon);
    }
    report();
  }
}

// The geodesic bound of geodesic3d.h: LB = Chebyshev bound + epsilon * the best Euclidean
// bound over a sweep of hop lengths (each hop gives a valid bound), times 1 - 1e-9 for the
// rounding of the sums (a lower value is still a bound). Raises bracket.lower_bound when it
// is higher, with a progress report after each step.
template <typename Report>
void GeodesicBound(const Geometry& geometry, const Reference3dSettings& settings,
                   Clock::time_point deadline, int threads, ReferenceBracket& bracket,
                   const Report& report) {
  const auto& problem = geometry.problem();
  const Point start{problem.start()[0], problem.start()[1], problem.start()[2]};
  const Point end{problem.end()[0], problem.end()[1], problem.end()[2]};
  const double epsilon = geometry.epsilon();
  const double grid_cells = static_cast<double>(geometry.grid().size()[0]) *
                            geometry.grid().size()[1] * geometry.grid().size()[2];
  int walk_subdivision =
      settings.geodesic_subdivision > 0
          ? settings.geodesic_subdivision
          : std::clamp(static_cast<int>(std::cbrt(6.4e7 / std::max(1.0, grid_cells))), 2, 8);
  double chebyshev =
      ChebyshevPathBound(geometry.grid(), start, end, walk_subdivision, deadline, threads);
  double straight = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    straight += (end[axis] - start[axis]) * (end[axis] - start[axis]);
  straight = std::sqrt(straight);
  // Both bounds need only the cells a trajectory better than the UB can pass: its L_2-length
  // is at most (UB - L_inf bound) / epsilon (its L_inf-length is at least the walk's bound),
  // so it lies in that ellipsoid round the start and the end. A trajectory outside costs more
  // than the UB, which the optimum does not.
  const bool prune =
      std::isfinite(bracket.upper_bound) && epsilon > 0.0 && std::isfinite(chebyshev);
  const auto ellipsoid = [&] {
    return EllipsoidCells(geometry.grid(), start, end,
                          (bracket.upper_bound - chebyshev) / epsilon * (1.0 + 1e-9));
  };
  CellGrid<3> layer_grid = prune ? ellipsoid() : geometry.grid();
  const auto box_cells = [&] {
    return static_cast<double>(layer_grid.size()[0]) * layer_grid.size()[1] * layer_grid.size()[2];
  };
  const auto subdivision_for = [&](double budget, int most) {
    return std::clamp(static_cast<int>(std::cbrt(budget / std::max(1.0, box_cells()))), 1, most);
  };
  // The walk again over the ellipsoid's cells, finer (a walk loses up to a sub-cell side):
  // sub-cells near 4e8 bits; then the ellipsoid of the higher bound, which is smaller.
  bool walk_cropped = false;
  if (prune && settings.geodesic_subdivision < 0) {
    const int fine_walk = subdivision_for(4e8, 8);
    if (fine_walk > walk_subdivision) {
      const double value = ChebyshevPathBound(layer_grid, start, end, fine_walk, deadline, threads);
      if (value > chebyshev) {
        chebyshev = value, walk_subdivision = fine_walk, walk_cropped = true;
        layer_grid = ellipsoid();
      }
    }
  }
  std::int64_t layer_cells = layer_grid.Count();
  bool in_corridor = false;
  const std::string walk_cells = walk_cropped
                                     ? fmt::format("1/{} cells of the ellipsoid", walk_subdivision)
                                     : fmt::format("1/{} cells", walk_subdivision);
  // Sub-cells for the Euclidean layers: a coarse sweep of hop lengths over layers near 3e7
  // sub-cells, then its best hops again over layers near 4e8, which lose less per hop (a hop
  // reaches up to a sub-cell diagonal further than its length). The tests' small grids: at
  // most 4 and 6 per side.
  const int coarse = subdivision_for(3e7, 4);
  int fine =
      settings.euclidean_subdivision > 0 ? settings.euclidean_subdivision : subdivision_for(4e8, 6);
  double euclidean = straight, best_hop = 0.0;
  int best_subdivision = coarse;
  const auto offer = [&] {
    const double value = (chebyshev + epsilon * euclidean) * (1.0 - 1e-9);
    if (!(value > bracket.lower_bound)) return;
    bracket.lower_bound = value;
    bracket.lower_method = fmt::format(
        "any-path geodesic bound: L_inf king walk over {} ({:.6f}) + {} x L_2 {} ({:.6f})",
        walk_cells, chebyshev, epsilon,
        best_hop > 0.0
            ? fmt::format(
                  "hop layers over 1/{} cells{}, hop {:.4g}", best_subdivision,
                  prune
                      ? fmt::format(" of the {} that a path under the UB can reach{}", layer_cells,
                                    in_corridor ? " (L_2 ellipsoid and L_inf corridor)" : "")
                      : std::string(),
                  best_hop)
            : "straight line",
        euclidean);
  };
  offer();
  report();
  if (std::isinf(chebyshev)) return;
  // The coarse sweep: hops from 1/2.5 to 1/5 of the straight distance, in geometric steps
  // (longer hops cut the corners of a path that bends within one, shorter ones lose a
  // sub-cell's reach per hop over more hops).
  const int hops = std::max(1, settings.euclidean_hops);
  for (int k = 0; k < hops && Clock::now() < deadline; ++k) {
    const double hop =
        straight / 2.5 * std::pow(0.5, hops == 1 ? 0.0 : static_cast<double>(k) / (hops - 1));
    const double value = EuclideanPathBound(layer_grid, start, end, hop, coarse, deadline, threads);
    if (value > euclidean) euclidean = value, best_hop = hop, best_subdivision = coarse;
    offer();
    report();
    if (std::isinf(euclidean)) return;
  }
  if (fine > coarse && best_hop > 0.0) {
    // A trajectory under the UB is also at most UB - epsilon * (the L_2 bound) long in L_inf, only
    // a little above the walk's bound: it stays near the L_inf-shortest paths, a corridor that the
    // walks from both ends find (ChebyshevCorridor). The fine layers cover only that corridor.
    if (prune && settings.corridor) {
      const CellGrid<3> corridor = ChebyshevCorridor(
          layer_grid, start, end, (bracket.upper_bound - epsilon * euclidean) * (1.0 + 1e-9),
          walk_subdivision, deadline, threads);
      if (settings.debug)
        settings.debug(fmt::format("L_inf corridor: {} of the ellipsoid's {} cells, box {}x{}x{}\n",
                                   corridor.Count(), layer_cells, corridor.size()[0],
                                   corridor.size()[1], corridor.size()[2]));
      if (corridor.Count() < layer_cells) {
        layer_grid = corridor;
        layer_cells = layer_grid.Count();
        in_corridor = true;
        if (settings.euclidean_subdivision <= 0) fine = subdivision_for(4e8, 8);
      }
    }
    // The fine layers, from the coarse sweep's best hop upwards: with the number of hops fixed,
    // the bound grows with the hop length until one hop fewer reaches the end, where it drops;
    // so climb in steps of 1.5 % while it grows, then halve the step past the drop.
    const int budget = std::max(0, settings.euclidean_fine_hops);
    double hop = best_hop, at_hop = -kInf, step = 1.015;
    for (int k = 0; k < budget && Clock::now() < deadline; ++k) {
      const double trial = k == 0 ? hop : hop * step;
      const double value =
          EuclideanPathBound(layer_grid, start, end, trial, fine, deadline, threads);
      if (value > euclidean) euclidean = value, best_hop = trial, best_subdivision = fine;
      offer();
      report();
      if (value >= at_hop) {
        hop = trial, at_hop = value;
      } else {
        step = std::sqrt(step);
      }
    }
  }
  Tradeoff(geometry, settings, start, end, chebyshev, euclidean, deadline, threads, bracket,
           report);
}

}  // namespace

ReferenceBracket SolveReference3d(const GridTrajectoryProblem<3>& problem,
                                  const ReferenceOptions& options,
                                  const Reference3dSettings& settings) {
  const Clock::time_point began = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - began).count(); };
  const auto after = [&](double seconds) {
    return began + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(std::max(0.0, seconds)));
  };
  const int n = problem.free_vertices();
  if (n > kMaxFreeVertices) {
    throw InputError(
        fmt::format("{}: the 3D reference solver takes at most {} free vertices, "
                    "got n = {}",
                    problem.name(), kMaxFreeVertices, n));
  }
  if (problem.workspace().cell_count() == 0)
    throw InputError(fmt::format("{}: the workspace grid is empty", problem.name()));
  const int threads = std::max(1, options.threads);
  const Clock::time_point deadline = after(options.time_limit_seconds);
  const Clock::time_point upper_deadline = after(settings.upper_share * options.time_limit_seconds);
  const Geometry geometry(problem);
  ReferenceBracket bracket;
  const Point straight = {geometry.end()[0] - geometry.start()[0],
                          geometry.end()[1] - geometry.start()[1],
                          geometry.end()[2] - geometry.start()[2]};
  bracket.lower_bound = geometry.GridNorm(straight);
  bracket.lower_method = "N(end - start)";
  const auto report = [&] {
    bracket.seconds = elapsed();
    if (options.progress) options.progress(bracket);
  };
  const auto offer = [&](const std::vector<double>& x, const std::string& method) {
    if (x.size() != static_cast<std::size_t>(3 * n) || !problem.IsFeasible(x)) return false;
    const double value = problem.Evaluate(x);
    if (!(value < bracket.upper_bound)) return false;
    bracket.upper_bound = value;
    bracket.x = x;
    bracket.upper_method = method;
    return true;
  };
  for (const ReferenceStart& start : options.starts) offer(start.x, start.origin);

  // Upper bound: candidate DP, then the polish of the best few paths, all by upper_deadline.
  const Cell<3> size = problem.workspace().size();
  const int largest = std::max({size[0], size[1], size[2]});
  const int spacing = std::max(1, (largest + 29) / 30);  // about 30 buckets per axis
  const Candidates candidates = MakeCandidates(geometry, spacing);
  std::vector<std::vector<Point>> paths =
      CandidatePaths(geometry, candidates, n, kPolishedPaths, threads, upper_deadline);
  const std::string dp_method =
      fmt::format("{}-hop DP over {} boundary and lattice points", n + 1, candidates.points.size());
  for (const auto& path : paths) offer(VertexVector(path), dp_method);
  report();
  double scale = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    scale = std::max(scale, problem.workspace().resolution()[axis]);
  // Small grids (the tests') need fewer kicks.
  const int kicks = largest >= 64 ? kKicks : kKicks / 8;
  // The polish: the known starts (a step of one cell: they are near a local optimum already)
  // and the DP's paths, each with its own random stream.
  struct Polished {
    std::vector<double> x;
    double step;
    std::string method;
  };
  std::vector<Polished> starts;
  for (const ReferenceStart& start : options.starts) {
    if (start.x.size() == static_cast<std::size_t>(3 * n) && problem.IsFeasible(start.x))
      starts.push_back({start.x, scale, PolishedOrigin(start.origin, ", pattern-search polished")});
  }
  const std::size_t known = starts.size();
  const std::string polish_method = dp_method + ", pattern search polish";
  for (const auto& path : paths)
    starts.push_back({VertexVector(path), spacing * scale, polish_method});
  std::size_t polished = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t p = 0; p < starts.size(); ++p) {
    if (Clock::now() > upper_deadline) continue;
    Polish(problem, starts[p].x, starts[p].step, 1e-7 * scale, kicks, 1 + p, upper_deadline);
#pragma omp critical
    {
      ++polished;
      offer(starts[p].x, starts[p].method);
      report();
    }
  }
  if (bracket.upper_method == polish_method) {
    bracket.upper_method =
        fmt::format("{}, the best of {} pattern-search polishes (of {} paths)", dp_method,
                    polished - std::min(polished, known), starts.size() - known);
  }
  report();

  // Lower bound, first: the geodesic bound of geodesic3d.h (any number of segments).
  if (settings.geodesic_subdivision != 0)
    GeodesicBound(geometry, settings, deadline, threads, bracket, report);
  const auto met = [&] {
    return (std::isinf(bracket.lower_bound) && bracket.lower_bound > 0) ||
           bracket.relative_gap() <= settings.target_gap;
  };

  // Then, while the gap is open: the box branch and bound against T = UB (1 - aim gap), until
  // the deadline.
  const double target =
      std::isfinite(bracket.upper_bound) ? bracket.upper_bound * (1.0 - settings.aim_gap) : kInf;
  BoxBranchAndBound search(geometry, n, threads, static_cast<std::size_t>(settings.box_budget));
  int rounds = 0;
  while (!met() && bracket.lower_bound < target && Clock::now() < deadline &&
         (settings.max_rounds == 0 || rounds < settings.max_rounds)) {
    const std::optional<double> value = search.Round(target, deadline);
    if (!value) break;  // cut by the deadline: the last complete round's LB stands
    ++rounds;
    if (*value > bracket.lower_bound) {
      bracket.lower_bound = *value;
      bracket.lower_method = fmt::format(
          "{}-hop DP over certified box-to-box weights, {} rounds of box branch and bound, {} "
          "boxes",
          n + 1, rounds, search.box_count());
    }
    report();
    if (search.done()) break;
  }
  if (settings.debug && rounds > 0)
    settings.debug(fmt::format("branch and bound, round {}: {} boxes; the DP's box path:\n{}",
                               rounds, search.box_count(), search.DescribePath()));
  // Certified: the gap target is met (every LB above is proven, whichever step gave it), or no
  // trajectory exists, proven by LB = +inf.
  bracket.certified = met();
  bracket.seconds = elapsed();
  return bracket;
}

}  // namespace trajbench
