#include "trajbench/reference/solve3d.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/clearance.h"
#include "trajbench/problems/detail/segment_cells.h"

namespace trajbench {
namespace {

using Point = std::array<double, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxFreeVertices = 8;
// The branch and bound aims at this relative gap below the UB (issue #10 asks for 2e-2).
constexpr double kTargetGap = 0.019;
// Boxes are not split below this side, in cells.
constexpr double kSmallestBox = 1.0 / 64.0;
// The finest sub-cells of the blocked test (2): 2^-6 of a cell.
constexpr int kDeepestLevel = 6;
// The UB's polish: the best DP paths polished, and the kicks per path.
constexpr int kPolishedPaths = 8;
constexpr int kKicks = 40;
// The box count the branch and bound aims to stay near.
constexpr std::size_t kBoxBudget = 12000;

using Clock = std::chrono::steady_clock;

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
  ClearanceGrid<3> member_clearance_;
  ClearanceGrid<3> blocked_clearance_;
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
// vertex, as vertex lists (n points, a stay repeated), feasible by construction.
std::vector<std::vector<Point>> CandidatePaths(const Geometry& geometry, const Candidates& c, int n,
                                               int keep, int threads) {
  const auto& problem = geometry.problem();
  const std::size_t m = c.points.size();
  // Visibility, symmetric, one bit per pair.
  std::vector<std::uint8_t> visible(m * m, 0);
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
  for (std::size_t a = 0; a < m; ++a) {
    visible[a * m + a] = 1;
    for (std::size_t b = a + 1; b < m; ++b) {
      visible[a * m + b] = problem.SegmentInside(c.points[a], c.points[b]) ? 1 : 0;
    }
  }
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < a; ++b) visible[a * m + b] = visible[b * m + a];
  std::vector<double> cost(m * m);
  const double epsilon = geometry.epsilon();
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b) {
      const Point& p = c.points[a];
      const Point& q = c.points[b];
      cost[a * m + b] =
          visible[a * m + b] ? Norm({q[0] - p[0], q[1] - p[1], q[2] - p[2]}, epsilon) : kInf;
    }
  // d[j][v]: the cheapest j-hop path from the start (index 0) to v; parent for backtracking.
  std::vector<std::vector<double>> d(static_cast<std::size_t>(n + 1), std::vector<double>(m, kInf));
  std::vector<std::vector<std::size_t>> parent(static_cast<std::size_t>(n + 1),
                                               std::vector<std::size_t>(m, 0));
  d[0][0] = 0.0;
  for (int j = 1; j <= n; ++j) {
    auto& now = d[static_cast<std::size_t>(j)];
    const auto& before = d[static_cast<std::size_t>(j - 1)];
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t v = 0; v < m; ++v) {
      double best = kInf;
      std::size_t from = 0;
      for (std::size_t u = 0; u < m; ++u) {
        const double value = before[u] + cost[u * m + v];
        if (value < best) best = value, from = u;
      }
      now[v] = best;
      parent[static_cast<std::size_t>(j)][v] = from;
    }
  }
  std::vector<std::pair<double, std::size_t>> finals;
  for (std::size_t v = 0; v < m; ++v) {
    const double value = d[static_cast<std::size_t>(n)][v] + cost[v * m + 1];
    if (value < kInf) finals.push_back({value, v});
  }
  std::sort(finals.begin(), finals.end());
  std::vector<std::vector<Point>> paths;
  for (const auto& [value, last] : finals) {
    if (static_cast<int>(paths.size()) >= keep) break;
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
                     double smallest_step, std::int64_t budget, Rng& rng) {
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
  while (step > smallest_step && evaluations < budget) {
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
              double smallest_step, int kicks, std::uint64_t seed) {
  Rng rng(seed);
  double fx = PatternSearch(problem, x, step, smallest_step, 400000, rng);
  const std::size_t vertices = x.size() / 3;
  for (int kick = 0; kick < kicks; ++kick) {
    std::vector<double> y = x;
    const std::size_t vertex = static_cast<std::size_t>(rng.UniformInt(vertices));
    const double size = step * (kick % 2 ? 0.25 : 1.0);
    for (int axis = 0; axis < 3; ++axis)
      y[3 * vertex + static_cast<std::size_t>(axis)] += size * rng.Normal();
    if (!problem.IsFeasible(y)) continue;
    const double fy = PatternSearch(problem, y, 0.25 * step, smallest_step, 100000, rng);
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

class BoxBranchAndBound {
 public:
  BoxBranchAndBound(const Geometry& geometry, int n, int threads)
      : geometry_(geometry), n_(n), threads_(threads) {
    start_ = {geometry.start(), geometry.start()};
    end_ = {geometry.end(), geometry.end()};
    const Cell<3> size = geometry.grid().size();
    const int largest = std::max({size[0], size[1], size[2]});
    int side = 1;
    while (largest / side > 24) side *= 2;
    for (int k = 0; k < size[2]; k += side)
      for (int j = 0; j < size[1]; j += side)
        for (int i = 0; i < size[0]; i += side) {
          Box box{{double(i), double(j), double(k)},
                  {double(std::min(i + side, size[0])), double(std::min(j + side, size[1])),
                   double(std::min(k + side, size[2]))}};
          if (Shrink(geometry, box)) boxes_.push_back(box);
        }
  }

  std::size_t box_count() const { return boxes_.size(); }

  // One round: the capped DP; returns min(target, DP value). Prunes and splits; sets done()
  // when nothing is left to split (the value reached target, or every live box is smallest).
  double Round(double target) {
    const std::size_t m = boxes_.size();
    // forward[i][B]: the cheapest relaxed cost start -> vertex i in B (i = 1..n);
    // backward[k][B]: B as vertex n + 1 - k -> end in k hops.
    std::vector<std::vector<double>> forward(static_cast<std::size_t>(n_ + 1),
                                             std::vector<double>(m, target));
    std::vector<std::vector<double>> backward(static_cast<std::size_t>(n_ + 1),
                                              std::vector<double>(m, target));
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads_)
    for (std::size_t b = 0; b < m; ++b) {
      forward[1][b] = std::min(target, Weight(start_, boxes_[b]));
      backward[1][b] = std::min(target, Weight(boxes_[b], end_));
    }
    for (int j = 2; j <= n_; ++j) {
      Layer(forward[static_cast<std::size_t>(j - 1)], forward[static_cast<std::size_t>(j)], target);
      Layer(backward[static_cast<std::size_t>(j - 1)], backward[static_cast<std::size_t>(j)],
            target);
    }
    double value = target;
    for (std::size_t b = 0; b < m; ++b)
      value = std::min(value, forward[static_cast<std::size_t>(n_)][b] + backward[1][b]);
    // Through-values: the cheapest relaxed trajectory with some vertex in B.
    std::vector<double> through(m, target);
    for (std::size_t b = 0; b < m; ++b)
      for (int i = 1; i <= n_; ++i)
        through[b] = std::min(through[b], forward[static_cast<std::size_t>(i)][b] +
                                              backward[static_cast<std::size_t>(n_ + 1 - i)][b]);
    done_ = value >= target;
    if (done_) return target;
    // Best first: split the live boxes below the middle of [value, target] in increasing
    // through-value (the DP's own path first), as many as keep the box count near the budget
    // (the DP costs the square of it); the count still grows by an eighth per round.
    const double split_below = value + 0.5 * (target - value);
    std::vector<std::size_t> live;
    for (std::size_t b = 0; b < m; ++b)
      if (through[b] < target) live.push_back(b);
    std::vector<std::size_t> by_value = live;
    std::stable_sort(by_value.begin(), by_value.end(),
                     [&](std::size_t x, std::size_t y) { return through[x] < through[y]; });
    const std::size_t growth =
        std::max(kBoxBudget > live.size() ? kBoxBudget - live.size() : 0, live.size() / 8 + 64);
    std::vector<char> split(m, 0);
    std::size_t added = 0;
    for (const std::size_t b : by_value) {
      if (through[b] > split_below || added + 7 > growth) break;
      if (boxes_[b].Radius() * 2 <= kSmallestBox) continue;
      split[b] = 1;
      added += 7;
    }
    std::vector<Box> next;
    bool split_any = false;
    for (const std::size_t b : live) {
      const Box& box = boxes_[b];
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
    boxes_ = std::move(next);
    done_ = !split_any;
    return value;
  }

  bool done() const { return done_; }

 private:
  double Weight(const Box& a, const Box& b) const {
    const double w = BoxWeight(geometry_, a, b);
    if (geometry_.CertainlyBlocked(a.Centre(), b.Centre(), std::max(a.Radius(), b.Radius())))
      return kInf;
    return w;
  }

  // after[B] = min(target, min_A before[A] + w(A, B)), trying A in increasing before[A] and
  // testing feasibility only where the box distance alone could still improve.
  void Layer(const std::vector<double>& before, std::vector<double>& after, double target) {
    const std::size_t m = boxes_.size();
    std::vector<std::size_t> order;
    for (std::size_t a = 0; a < m; ++a)
      if (before[a] < target) order.push_back(a);
    std::sort(order.begin(), order.end(),
              [&](std::size_t x, std::size_t y) { return before[x] < before[y]; });
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads_)
    for (std::size_t b = 0; b < m; ++b) {
      double best = target;
      for (const std::size_t a : order) {
        if (before[a] >= best) break;
        const double distance = BoxWeight(geometry_, boxes_[a], boxes_[b]);
        if (before[a] + distance >= best) continue;
        if (geometry_.CertainlyBlocked(boxes_[a].Centre(), boxes_[b].Centre(),
                                       std::max(boxes_[a].Radius(), boxes_[b].Radius())))
          continue;
        best = before[a] + distance;
      }
      after[b] = best;
    }
  }

  const Geometry& geometry_;
  int n_;
  int threads_;
  Box start_, end_;
  std::vector<Box> boxes_;
  bool done_ = false;
};

}  // namespace

ReferenceBracket SolveReference3d(const GridTrajectoryProblem<3>& problem,
                                  const ReferenceOptions& options) {
  const Clock::time_point began = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - began).count(); };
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

  // Upper bound: candidate DP, then the polish of the best few paths.
  const Cell<3> size = problem.workspace().size();
  const int largest = std::max({size[0], size[1], size[2]});
  const int spacing = std::max(1, largest / 30);
  const Candidates candidates = MakeCandidates(geometry, spacing);
  const std::vector<std::vector<Point>> paths =
      CandidatePaths(geometry, candidates, n, kPolishedPaths, threads);
  double scale = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    scale = std::max(scale, problem.workspace().resolution()[axis]);
  // Small grids (the tests') need fewer kicks.
  const int kicks = largest >= 64 ? kKicks : kKicks / 8;
  std::vector<std::vector<double>> polished(paths.size());
  std::vector<double> values(paths.size(), kInf);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t p = 0; p < paths.size(); ++p) {
    polished[p] = VertexVector(paths[p]);
    values[p] = Polish(problem, polished[p], spacing * scale, 1e-7 * scale, kicks, 1 + p);
  }
  for (std::size_t p = 0; p < paths.size(); ++p) {
    if (values[p] < bracket.upper_bound && problem.IsFeasible(polished[p])) {
      bracket.upper_bound = values[p];
      bracket.x = polished[p];
    }
  }
  bracket.upper_method = fmt::format(
      "{}-hop DP over {} boundary and lattice points, pattern search polish of {} paths", n + 1,
      candidates.points.size(), paths.size());
  report();

  // Lower bound: the box branch and bound against T = UB (1 - target gap).
  const double target =
      std::isfinite(bracket.upper_bound) ? bracket.upper_bound * (1.0 - kTargetGap) : kInf;
  BoxBranchAndBound search(geometry, n, threads);
  int rounds = 0;
  bool finished = false;
  while (elapsed() < options.time_limit_seconds) {
    const double value = search.Round(target);
    ++rounds;
    if (value > bracket.lower_bound) {
      bracket.lower_bound = value;
      bracket.lower_method = fmt::format(
          "{}-hop DP over certified box-to-box weights, {} rounds of box branch and bound, {} "
          "boxes",
          n + 1, rounds, search.box_count());
    }
    report();
    if (search.done()) {
      finished = true;
      break;
    }
  }
  bracket.certified = finished;
  bracket.seconds = elapsed();
  return bracket;
}

}  // namespace trajbench
