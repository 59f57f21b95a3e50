#include "trajbench/reference/solve2d.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <numeric>
#include <queue>
#include <vector>

#include "trajbench/core/rng.h"
#include "trajbench/problems/detail/segment_cells.h"
#include "trajbench/reference/clock.h"

namespace trajbench {
namespace {

using Point = std::array<double, 2>;
constexpr double kInf = std::numeric_limits<double>::infinity();

class Clock {
 public:
  explicit Clock(double limit) : limit_(limit), start_(CpuClock::now()) {}
  double Seconds() const { return std::chrono::duration<double>(CpuClock::now() - start_).count(); }
  bool Expired() const { return Seconds() > limit_; }

 private:
  double limit_;
  CpuClock::time_point start_;  // the time limit is CPU time (clock.h)
};

// The workspace in grid coordinates, with what both bounds need.
class Geometry {
 public:
  explicit Geometry(const GridTrajectoryProblem<2>& problem)
      : problem_(problem),
        grid_(problem.workspace()),
        nx_(grid_.size()[0]),
        ny_(grid_.size()[1]),
        scale_{grid_.resolution()[0], grid_.resolution()[1]},
        epsilon_(problem.weights().epsilon) {
    ComputeBlockedRadius();
    free_prefix_.assign(static_cast<std::size_t>((nx_ + 1) * (ny_ + 1)), 0);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        Prefix(i + 1, j + 1) =
            Prefix(i, j + 1) + Prefix(i + 1, j) - Prefix(i, j) + (Blocked(i, j) ? 0 : 1);
      }
    }
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  const GridTrajectoryProblem<2>& problem() const { return problem_; }

  bool Blocked(int i, int j) const { return !grid_.Contains({i, j}); }

  // N(d) for a difference d in grid units.
  double Norm(double du, double dv) const {
    const double a = std::abs(du * scale_[0]);
    const double b = std::abs(dv * scale_[1]);
    return std::max(a, b) + epsilon_ * std::sqrt(a * a + b * b);
  }
  double Norm(const Point& from, const Point& to) const {
    return Norm(to[0] - from[0], to[1] - from[1]);
  }

  Point ToGrid(const std::vector<double>& q) const {
    return {grid_.ToGrid(0, q[0]), grid_.ToGrid(1, q[1])};
  }
  Point ToReal(const Point& u) const { return {grid_.FromGrid(0, u[0]), grid_.FromGrid(1, u[1])}; }

  // The task's own test, in grid coordinates.
  bool Feasible(const Point& from, const Point& to) const {
    return problem_.SegmentInside(ToReal(from), ToReal(to));
  }

  // Whether the segment misses the interior of the blocked set (it may touch its boundary):
  // the visibility of the closure of the free set. Between two consecutive grid-line
  // crossings the open piece lies in one open cell, or on one grid line between two cells.
  bool ClosureVisible(const Point& a, const Point& b) const {
    const double du = b[0] - a[0], dv = b[1] - a[1];
    if (du == 0.0 && dv == 0.0) return true;
    // The crossing parameters of the vertical lines (axis 0) and horizontal ones (axis 1).
    struct Crossings {
      double origin, delta;
      int next, last, step;
      double Time() const { return (next - origin) / delta; }
      bool Done() const { return step == 0 || (step > 0 ? next > last : next < last); }
    };
    const auto make = [](double from, double to) {
      Crossings c{from, to - from, 0, 0, 0};
      if (to > from) {
        c.step = 1, c.next = static_cast<int>(std::floor(from)) + 1;
        c.last = static_cast<int>(std::ceil(to)) - 1;
      } else if (to < from) {
        c.step = -1, c.next = static_cast<int>(std::ceil(from)) - 1;
        c.last = static_cast<int>(std::floor(to)) + 1;
      }
      return c;
    };
    Crossings x = make(a[0], b[0]), y = make(a[1], b[1]);
    const bool on_x_line = du == 0.0 && a[0] == std::floor(a[0]);
    const bool on_y_line = dv == 0.0 && a[1] == std::floor(a[1]);
    double previous = 0.0;
    while (true) {
      const double tx = x.Done() ? kInf : x.Time();
      const double ty = y.Done() ? kInf : y.Time();
      const double next = std::min({tx, ty, 1.0});
      if (next > previous) {
        const double t = 0.5 * (previous + next);
        const double mu = a[0] + t * du, mv = a[1] + t * dv;
        const int i = static_cast<int>(std::floor(mu)), j = static_cast<int>(std::floor(mv));
        if (on_x_line) {
          const int line = static_cast<int>(a[0]);
          if (Blocked(line - 1, j) && Blocked(line, j)) return false;
        } else if (on_y_line) {
          const int line = static_cast<int>(a[1]);
          if (Blocked(i, line - 1) && Blocked(i, line)) return false;
        } else if (Blocked(i, j)) {
          return false;
        }
      }
      if (next >= 1.0) return true;
      previous = next;
      if (tx == next) x.next += x.step;
      if (ty == next) y.next += y.step;
    }
  }

  // Lower bound 2 (b): whether every segment from a box of radius r_a around `a` to one of
  // radius r_b around `b` (grid units, Chebyshev) meets a blocked cell.
  bool PairForbidden(const Point& a, const Point& b, double radius) const {
    bool forbidden = false;
    TraverseSegment<2>(a, b, [&](const Cell<2>& cell) {
      const int k = BlockedRadius(cell);
      if (k < 0) return true;  // free
      if (k >= radius) {
        forbidden = true;
        return false;
      }
      // The cell shrunk by radius - k on every side: a point there has its ball in the
      // blocked cells around it. A hair more shrinking keeps rounding on the safe side.
      const double shrink = radius - k + 1e-9;
      if (shrink >= 0.5) return true;
      if (SegmentMeetsBox(a, b, cell[0] + shrink, cell[1] + shrink, cell[0] + 1 - shrink,
                          cell[1] + 1 - shrink)) {
        forbidden = true;
        return false;
      }
      return true;
    });
    return forbidden;
  }

  // Whether any free cell meets the closed box [x0, x1] x [y0, y1] (grid units).
  bool BoxTouchesFree(double x0, double y0, double x1, double y1) const {
    const int i0 = std::max(0, static_cast<int>(std::ceil(x0)) - 1);
    const int j0 = std::max(0, static_cast<int>(std::ceil(y0)) - 1);
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor(x1)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor(y1)));
    if (i0 > i1 || j0 > j1) return false;
    return Prefix(i1 + 1, j1 + 1) - Prefix(i0, j1 + 1) - Prefix(i1 + 1, j0) + Prefix(i0, j0) > 0;
  }

  // -1 for a free cell; else k >= 0, the largest k such that every cell within Chebyshev
  // distance k is blocked (0 for cells outside the grid: a safe underestimate).
  int BlockedRadius(const Cell<2>& cell) const {
    if (!grid_.InRange(cell)) return 0;
    return blocked_radius_[static_cast<std::size_t>(cell[1] * nx_ + cell[0])];
  }

 private:
  static bool SegmentMeetsBox(const Point& a, const Point& b, double x0, double y0, double x1,
                              double y1) {
    double t0 = 0.0, t1 = 1.0;
    const double lower[2] = {x0, y0}, upper[2] = {x1, y1};
    for (int axis = 0; axis < 2; ++axis) {
      const double d = b[axis] - a[axis];
      if (d == 0.0) {
        if (a[axis] < lower[axis] || a[axis] > upper[axis]) return false;
        continue;
      }
      double ta = (lower[axis] - a[axis]) / d, tb = (upper[axis] - a[axis]) / d;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta), t1 = std::min(t1, tb);
      if (t0 > t1) return false;
    }
    return true;
  }

  // Chebyshev distance to the nearest free cell, minus one, by a breadth-first search over
  // the 8-neighbourhood from every free cell.
  void ComputeBlockedRadius() {
    const std::size_t count = static_cast<std::size_t>(nx_ * ny_);
    std::vector<int> distance(count, std::numeric_limits<int>::max());
    std::deque<int> queue;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        if (!Blocked(i, j)) {
          distance[static_cast<std::size_t>(j * nx_ + i)] = 0;
          queue.push_back(j * nx_ + i);
        }
      }
    }
    while (!queue.empty()) {
      const int index = queue.front();
      queue.pop_front();
      const int i = index % nx_, j = index / nx_;
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          const int u = i + di, v = j + dj;
          if (u < 0 || v < 0 || u >= nx_ || v >= ny_) continue;
          auto& d = distance[static_cast<std::size_t>(v * nx_ + u)];
          if (d > distance[static_cast<std::size_t>(index)] + 1) {
            d = distance[static_cast<std::size_t>(index)] + 1;
            queue.push_back(v * nx_ + u);
          }
        }
      }
    }
    blocked_radius_.resize(count);
    for (std::size_t c = 0; c < count; ++c) {
      blocked_radius_[c] =
          distance[c] == std::numeric_limits<int>::max() ? std::max(nx_, ny_) : distance[c] - 1;
    }
  }

  int& Prefix(int i, int j) { return free_prefix_[static_cast<std::size_t>(j * (nx_ + 1) + i)]; }
  int Prefix(int i, int j) const {
    return free_prefix_[static_cast<std::size_t>(j * (nx_ + 1) + i)];
  }

  const GridTrajectoryProblem<2>& problem_;
  const CellGrid<2>& grid_;
  int nx_, ny_;
  std::array<double, 2> scale_;
  double epsilon_;
  std::vector<int> blocked_radius_;
  std::vector<int> free_prefix_;
};

// The grid vertices where the blocked set has a convex corner: one blocked cell of the four
// around it, or two diagonal ones (a pinch). `into` receives, for the upper bound, the
// directions (+-1, +-1) into the free cells diagonal to a blocked one.
struct Corner {
  Point at;
  std::vector<std::array<int, 2>> into;
};

std::vector<Corner> ConvexCorners(const Geometry& geometry) {
  std::vector<Corner> corners;
  for (int j = 0; j <= geometry.ny(); ++j) {
    for (int i = 0; i <= geometry.nx(); ++i) {
      // Cells around vertex (i, j), by the direction (sx, sy) from the vertex into them.
      const bool sw = geometry.Blocked(i - 1, j - 1), se = geometry.Blocked(i, j - 1);
      const bool nw = geometry.Blocked(i - 1, j), ne = geometry.Blocked(i, j);
      const int blocked = sw + se + nw + ne;
      const bool pinch = blocked == 2 && sw == ne;
      if (blocked != 1 && !pinch) continue;
      Corner corner{{static_cast<double>(i), static_cast<double>(j)}, {}};
      if (!ne && sw) corner.into.push_back({1, 1});
      if (!sw && ne) corner.into.push_back({-1, -1});
      if (!nw && se) corner.into.push_back({-1, 1});
      if (!se && nw) corner.into.push_back({1, -1});
      corners.push_back(std::move(corner));
    }
  }
  return corners;
}

// Lower bound 1: Dijkstra over start, end and the exact convex corners, edges by
// ClosureVisible. Returns the length and the number of segments of the shortest path.
struct ShortestPath {
  double length = kInf;
  int segments = 0;                      // -1 when cut by the time limit
  std::vector<Point> path;               // start, corners..., end
  std::vector<std::array<int, 2>> into;  // per point: a direction into the free side
};

ShortestPath UnconstrainedShortestPath(const Geometry& geometry, const Point& start,
                                       const Point& end, const std::vector<Corner>& corners,
                                       const Clock& clock) {
  std::vector<Point> nodes = {start, end};
  for (const auto& corner : corners) nodes.push_back(corner.at);
  const std::size_t count = nodes.size();
  std::vector<double> distance(count, kInf);
  std::vector<int> hops(count, 0);
  std::vector<int> parent(count, -1);
  std::vector<char> done(count, 0);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  distance[0] = 0.0;
  queue.push({0.0, 0});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = 1;
    if (u == 1) {
      ShortestPath result{d, hops[1], {}, {}};
      for (int v = 1; v >= 0; v = parent[static_cast<std::size_t>(v)]) {
        result.path.push_back(nodes[static_cast<std::size_t>(v)]);
        result.into.push_back(v >= 2 && !corners[static_cast<std::size_t>(v) - 2].into.empty()
                                  ? corners[static_cast<std::size_t>(v) - 2].into.front()
                                  : std::array<int, 2>{0, 0});
      }
      std::reverse(result.path.begin(), result.path.end());
      std::reverse(result.into.begin(), result.into.end());
      return result;
    }
    // Out of time: every path to the end is at least as long as the least unsettled label.
    if (clock.Expired()) return {d, -1, {}, {}};
    for (std::size_t v = 0; v < count; ++v) {
      if (done[v]) continue;
      const double candidate = d + geometry.Norm(nodes[u], nodes[v]);
      if (!(candidate < distance[v])) continue;
      if (!geometry.ClosureVisible(nodes[u], nodes[v])) continue;
      distance[v] = candidate;
      hops[v] = hops[u] + 1;
      parent[v] = static_cast<int>(u);
      queue.push({candidate, v});
    }
  }
  // Ran out of time: the least unsettled distance bounds every path's length from below.
  if (!queue.empty()) return {std::min(queue.top().first, distance[1]), -1, {}, {}};
  return {};  // the end is not reachable even in the closure: no feasible trajectory
}

// The best corner path of at most n + 1 segments through the pulled corners; empty if none.
std::vector<Point> HopLimitedCornerPath(const Geometry& geometry, const Point& start,
                                        const Point& end, const std::vector<Corner>& corners,
                                        double margin, int segments, const Clock& clock) {
  std::vector<Point> nodes = {start, end};
  for (const auto& corner : corners) {
    for (const auto& into : corner.into)
      nodes.push_back({corner.at[0] + margin * into[0], corner.at[1] + margin * into[1]});
  }
  const std::size_t count = nodes.size();
  // 0 unknown, 1 feasible, 2 not.
  std::vector<std::uint8_t> visible(count * count, 0);
  const auto feasible = [&](std::size_t u, std::size_t v) {
    auto& known = visible[u * count + v];
    if (known == 0) {
      known = geometry.Feasible(nodes[u], nodes[v]) ? 1 : 2;
      visible[v * count + u] = known;
    }
    return known == 1;
  };
  std::vector<double> to_end(count);
  for (std::size_t v = 0; v < count; ++v) to_end[v] = geometry.Norm(nodes[v], end);
  std::vector<std::vector<double>> distance(static_cast<std::size_t>(segments + 1),
                                            std::vector<double>(count, kInf));
  std::vector<std::vector<int>> parent(static_cast<std::size_t>(segments + 1),
                                       std::vector<int>(count, -1));
  distance[0][0] = 0.0;
  double best_end = kInf;
  for (int j = 1; j <= segments && !clock.Expired(); ++j) {
    auto& current = distance[static_cast<std::size_t>(j)];
    const auto& previous = distance[static_cast<std::size_t>(j - 1)];
    current = previous;
    for (std::size_t v = 0; v < count; ++v) parent[static_cast<std::size_t>(j)][v] = -1;
    for (std::size_t u = 0; u < count; ++u) {
      if (!std::isfinite(previous[u])) continue;
      for (std::size_t v = 1; v < count; ++v) {
        if (v == u) continue;
        const double candidate = previous[u] + geometry.Norm(nodes[u], nodes[v]);
        if (!(candidate < current[v]) || !(candidate + to_end[v] < best_end)) continue;
        if (j == segments && v != 1) continue;
        if (!feasible(u, v)) continue;
        current[v] = candidate;
        parent[static_cast<std::size_t>(j)][v] = static_cast<int>(u);
        if (v == 1) best_end = candidate;
      }
    }
  }
  if (!std::isfinite(distance[static_cast<std::size_t>(segments)][1])) return {};
  std::vector<Point> path = {end};
  std::size_t v = 1;
  for (int j = segments; j >= 1; --j) {
    const int u = parent[static_cast<std::size_t>(j)][v];
    if (u < 0) continue;  // this layer kept the previous one's value
    path.push_back(nodes[static_cast<std::size_t>(u)]);
    v = static_cast<std::size_t>(u);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// Start, vertices..., end (grid units) -> the decision vector (real units), with vertices
// added at the midpoints of the longest segments until there are n.
std::vector<double> ToDecisionVector(const Geometry& geometry, std::vector<Point> path, int n) {
  while (static_cast<int>(path.size()) < n + 2) {
    std::size_t longest = 0;
    double length = -1.0;
    for (std::size_t s = 0; s + 1 < path.size(); ++s) {
      const double l = geometry.Norm(path[s], path[s + 1]);
      if (l > length) length = l, longest = s;
    }
    const Point mid = {0.5 * (path[longest][0] + path[longest + 1][0]),
                       0.5 * (path[longest][1] + path[longest + 1][1])};
    path.insert(path.begin() + static_cast<std::ptrdiff_t>(longest) + 1, mid);
  }
  std::vector<double> x;
  for (std::size_t s = 1; s + 1 < path.size(); ++s) {
    const Point q = geometry.ToReal(path[s]);
    x.push_back(q[0]);
    x.push_back(q[1]);
  }
  return x;
}

// A compass search on F' (the task's Evaluate): moves of one vertex, of two neighbouring
// vertices together, and of all of them, in the eight directions, halving the step from
// `step` down to `finest`. Every accepted move lowers F', so a feasible start stays feasible.
double Polish(const GridTrajectoryProblem<2>& problem, std::vector<double>& x, double step,
              double finest, bool random, const Clock& clock) {
  const int n = problem.free_vertices();
  double value = problem.Evaluate(x);
  static constexpr int kDirections[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                            {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
  std::vector<std::pair<int, int>> groups;  // vertex ranges [first, last]
  for (int i = 0; i < n; ++i) groups.push_back({i, i});
  for (int i = 0; i + 1 < n; ++i) groups.push_back({i, i + 1});
  if (n > 2) groups.push_back({0, n - 1});
  std::vector<double> trial = x;
  Rng rng(0x5eed2d);
  for (; step >= finest && !clock.Expired(); step *= 0.5) {
    bool improved = true;
    for (int round = 0; improved && round < 200; ++round) {
      improved = false;
      // Random directions in the whole space (a fixed stream): they follow a ridge of the
      // constraints that the axis and diagonal moves cannot.
      for (int r = 0; random && r < 16 * n; ++r) {
        trial = x;
        for (double& coordinate : trial) coordinate += step * (2.0 * rng.Uniform() - 1.0);
        const double candidate = problem.Evaluate(trial);
        if (candidate < value) {
          value = candidate;
          x = trial;
          improved = true;
        }
      }
      for (const auto& [first, last] : groups) {
        for (const auto& direction : kDirections) {
          trial = x;
          for (int i = first; i <= last; ++i) {
            trial[static_cast<std::size_t>(2 * i)] += step * direction[0];
            trial[static_cast<std::size_t>(2 * i + 1)] += step * direction[1];
          }
          const double candidate = problem.Evaluate(trial);
          if (candidate < value) {
            value = candidate;
            x = trial;
            improved = true;
          }
        }
      }
    }
  }
  return value;
}

// Lower bound 2: the boxes of the partition and their inherited bounds.
struct Boxes {
  int n = 0;
  std::vector<Point> lower;         // grid units
  std::vector<double> side;         // grid units
  std::vector<double> forward_lb;   // [box * (n + 1) + i], i = 1..n: f_i lower bounds
  std::vector<double> backward_lb;  // b_i lower bounds
  std::size_t size() const { return side.size(); }
  void Add(const Point& at, double s, const double* forward, const double* backward) {
    lower.push_back(at);
    side.push_back(s);
    for (int i = 0; i <= n; ++i) {
      forward_lb.push_back(forward ? forward[i] : 0.0);
      backward_lb.push_back(backward ? backward[i] : 0.0);
    }
  }
  Point Centre(std::size_t b) const {
    return {lower[b][0] + 0.5 * side[b], lower[b][1] + 0.5 * side[b]};
  }
};

// min N over the differences of two boxes (centres ca, cb, radii ra, rb): the clamp of 0.
double PairWeight(const Geometry& geometry, const Point& ca, double ra, const Point& cb,
                  double rb) {
  const double r = ra + rb;
  const auto clamp = [r](double d) { return d > r ? d - r : (d < -r ? d + r : 0.0); };
  return geometry.Norm(clamp(cb[0] - ca[0]), clamp(cb[1] - ca[1]));
}

// The boxes in `order` sorted by their value in a layer, `values[box * stride + layer]`, lowest
// first; returns how many of those values are finite: the prefix a relaxation scans.
std::size_t SortByLayer(std::vector<std::size_t>& order, const std::vector<double>& values,
                        std::size_t stride, int layer) {
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return values[a * stride + layer] < values[b * stride + layer];
  });
  std::size_t reachable = 0;
  while (reachable < order.size() && std::isfinite(values[order[reachable] * stride + layer]))
    ++reachable;
  return reachable;
}

// One box's step of the DP: the least value[a] + PairWeight over the first `reachable` boxes a
// of `order` (sorted by value[a], so the scan stops at the first whose value alone exceeds the
// best so far), skipping forbidden pairs. Forward the pair runs a -> b (f_i from f_{i-1}),
// backward b -> a (b_i from b_{i+1}); each direction keeps its own argument order, so the sums
// are the same to the bit. Lowers `best` and returns the box that gave it, -1 for none.
template <bool kForward>
int Relax(const Geometry& geometry, const std::vector<Point>& centre,
          const std::vector<double>& radius, const std::vector<std::size_t>& order,
          std::size_t reachable, const std::vector<double>& values, std::size_t stride, int layer,
          std::size_t b, double& best) {
  int best_box = -1;
  for (std::size_t k = 0; k < reachable; ++k) {
    const std::size_t a = order[k];
    const double prior = values[a * stride + layer];
    if (prior > best) break;
    const double value =
        prior + (kForward ? PairWeight(geometry, centre[a], radius[a], centre[b], radius[b])
                          : PairWeight(geometry, centre[b], radius[b], centre[a], radius[a]));
    if (value > best) continue;
    if (kForward ? geometry.PairForbidden(centre[a], centre[b], std::max(radius[a], radius[b]))
                 : geometry.PairForbidden(centre[b], centre[a], std::max(radius[b], radius[a])))
      continue;
    best = value;
    best_box = static_cast<int>(a);
  }
  return best_box;
}

struct DpResult {
  double lower_bound = kInf;
  std::vector<double> forward, backward;  // [box * (n + 1) + i]
  std::vector<std::size_t> chain;         // the best chain's boxes, vertex 1..n
  bool complete = false;
};

DpResult BoxDp(const Geometry& geometry, const Boxes& boxes, const Point& start, const Point& end,
               double upper, int threads, const Clock& clock) {
  const int n = boxes.n;
  const std::size_t count = boxes.size();
  const std::size_t stride = static_cast<std::size_t>(n + 1);
  const double slack = 1e-12 * std::max(1.0, std::abs(upper));
  const double limit = upper + slack;
  DpResult result;
  result.forward.assign(count * stride, kInf);
  result.backward.assign(count * stride, kInf);
  std::vector<int> parent(count * stride, -1);
  std::vector<Point> centre(count);
  std::vector<double> radius(count);
  for (std::size_t b = 0; b < count; ++b) {
    centre[b] = boxes.Centre(b);
    radius[b] = 0.5 * boxes.side[b];
  }
  auto& f = result.forward;
  auto& g = result.backward;
  // Forward: f_1 from the start, then f_i from f_{i-1}.
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads)
  for (std::size_t b = 0; b < count; ++b) {
    const double value = PairWeight(geometry, start, 0.0, centre[b], radius[b]);
    if (value + boxes.backward_lb[b * stride + 1] > limit) continue;
    if (geometry.PairForbidden(start, centre[b], radius[b])) continue;
    f[b * stride + 1] = std::max(value, boxes.forward_lb[b * stride + 1]);
  }
  std::vector<std::size_t> order(count);
  for (int i = 2; i <= n; ++i) {
    if (clock.Expired()) return result;
    const std::size_t reachable = SortByLayer(order, f, stride, i - 1);
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
    for (std::size_t b = 0; b < count; ++b) {
      if (clock.Expired()) continue;
      double best = limit - boxes.backward_lb[b * stride + i];
      const int best_parent =
          Relax<true>(geometry, centre, radius, order, reachable, f, stride, i - 1, b, best);
      if (best_parent >= 0) {
        f[b * stride + i] = std::max(best, boxes.forward_lb[b * stride + i]);
        parent[b * stride + i] = best_parent;
      }
    }
  }
  if (clock.Expired()) return result;
    // Backward: b_n to the end, then b_i from b_{i+1}, only where f_i leaves room under UB.
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads)
  for (std::size_t b = 0; b < count; ++b) {
    if (!(f[b * stride + n] <= limit)) continue;
    const double value = PairWeight(geometry, centre[b], radius[b], end, 0.0);
    if (f[b * stride + n] + value > limit) continue;
    if (geometry.PairForbidden(centre[b], end, radius[b])) continue;
    g[b * stride + n] = std::max(value, boxes.backward_lb[b * stride + n]);
  }
  for (int i = n - 1; i >= 1; --i) {
    if (clock.Expired()) return result;
    const std::size_t reachable = SortByLayer(order, g, stride, i + 1);
#pragma omp parallel for schedule(dynamic, 16) num_threads(threads)
    for (std::size_t b = 0; b < count; ++b) {
      if (clock.Expired() || !(f[b * stride + i] <= limit)) continue;
      double best = limit - f[b * stride + i];
      if (Relax<false>(geometry, centre, radius, order, reachable, g, stride, i + 1, b, best) >= 0)
        g[b * stride + i] = std::max(best, boxes.backward_lb[b * stride + i]);
    }
  }
  if (clock.Expired()) return result;
  // The bound: the best complete chain, start -> B_n -> end.
  std::size_t last = count;
  for (std::size_t b = 0; b < count; ++b) {
    const double total = f[b * stride + n] + g[b * stride + n];
    if (total < result.lower_bound) result.lower_bound = total, last = b;
  }
  if (last < count) {
    result.chain.assign(static_cast<std::size_t>(n), 0);
    std::size_t b = last;
    for (int i = n; i >= 1; --i) {
      result.chain[static_cast<std::size_t>(i - 1)] = b;
      if (i > 1) b = static_cast<std::size_t>(parent[b * stride + i]);
    }
  }
  result.complete = true;
  return result;
}

}  // namespace

ReferenceBracket SolveReference2d(const GridTrajectoryProblem<2>& problem,
                                  const ReferenceOptions& options,
                                  const Reference2dSettings& settings) {
  const Clock clock(options.time_limit_seconds);
  const Geometry geometry(problem);
  const int n = problem.free_vertices();
  const Point start = geometry.ToGrid(problem.start());
  const Point end = geometry.ToGrid(problem.end());
  ReferenceBracket bracket;
  const auto finish = [&]() {
    // Times 1 - 1e-12: F' and the bound are sums of a few norms each, rounded differently, so
    // where the bracket closes a trial's F' may come out an ulp or two below the bound's sum.
    bracket.lower_bound = std::min(bracket.lower_bound, bracket.upper_bound) * (1.0 - 1e-12);
    bracket.seconds = clock.Seconds();
    if (options.progress) options.progress(bracket);
    return bracket;
  };
  const auto met = [&] { return bracket.relative_gap() <= settings.target_gap; };

  // The cheapest bound: the straight line.
  bracket.lower_bound = geometry.Norm(start, end);
  bracket.lower_method = "N(end - start)";

  const std::vector<Corner> corners = ConvexCorners(geometry);
  const ShortestPath unconstrained =
      UnconstrainedShortestPath(geometry, start, end, corners, clock);
  const double shortest = unconstrained.length;
  const int shortest_segments = unconstrained.segments;
  if (shortest > bracket.lower_bound) {
    bracket.lower_bound = shortest;
    bracket.lower_method = fmt::format(
        "unconstrained shortest path in the closure of the free set ({} corners, {} segments)",
        corners.size(), shortest_segments);
  }
  if (!std::isfinite(shortest)) {
    bracket.lower_method = "proven infeasible: the end is not reachable from the start";
    bracket.certified = true;
    return finish();
  }
  if (options.progress) options.progress(bracket);

  // The upper bound: the best corner path of at most n + 1 segments, polished.
  const std::vector<Point> path =
      HopLimitedCornerPath(geometry, start, end, corners, settings.margin, n + 1, clock);
  const auto offer = [&](std::vector<double> x, double step, const std::string& method) {
    Polish(problem, x, step, 1e-10, false, clock);
    Polish(problem, x, 0.01, 1e-10, true, clock);  // then along the constraints' ridges
    const double value = problem.Evaluate(x);
    if (problem.IsFeasible(x) && value < bracket.upper_bound) {
      bracket.upper_bound = value;
      bracket.x = std::move(x);
      bracket.upper_method = method;
    }
  };
  if (!path.empty()) {
    const int segments = static_cast<int>(path.size()) - 1;
    offer(ToDecisionVector(geometry, path, n), 1.0,
          fmt::format("hop-limited corner path ({} segments, unconstrained shortest needs {}), "
                      "compass-polished on F'",
                      segments, shortest_segments));
  }
  // The known starts (trials' best points, say): polished from a quarter of a cell.
  for (const ReferenceStart& known : options.starts) {
    if (known.x.size() == static_cast<std::size_t>(2 * n) && problem.IsFeasible(known.x))
      offer(known.x, 0.25, PolishedOrigin(known.origin, ", compass-polished on F'"));
  }
  // Where the shortest path has too many bends, every choice of n of them (pulled off their
  // corners) is a start for the polish: the best n-vertex paths bend near the obstacle.
  const int bends = static_cast<int>(unconstrained.path.size()) - 2;
  if (bends > n && !met()) {
    std::vector<int> choice(static_cast<std::size_t>(n));
    std::iota(choice.begin(), choice.end(), 1);
    for (int starts = 0; starts < 400 && !clock.Expired(); ++starts) {
      std::vector<Point> subset = {start};
      for (int c : choice) {
        const auto& at = unconstrained.path[static_cast<std::size_t>(c)];
        const auto& into = unconstrained.into[static_cast<std::size_t>(c)];
        subset.push_back({at[0] + 1e-3 * into[0], at[1] + 1e-3 * into[1]});
      }
      subset.push_back(end);
      for (double step : {2.0, 0.5}) {
        offer(ToDecisionVector(geometry, subset, n), step,
              fmt::format("{} of the {} bends of the unconstrained shortest path, "
                          "compass-polished on F'",
                          n, bends));
      }
      // The same choice read as segments: keep the path's segments 0, the chosen ones and the
      // last (through the pulled bends), and put each vertex where two kept lines meet, in
      // free space, as the best n-vertex paths do.
      std::vector<Point> pulled;
      for (std::size_t c = 0; c < unconstrained.path.size(); ++c) {
        const auto& at = unconstrained.path[c];
        const auto& into = unconstrained.into[c];
        pulled.push_back({at[0] + 1e-3 * into[0], at[1] + 1e-3 * into[1]});
      }
      std::vector<int> kept = {0};
      for (int c : choice) kept.push_back(c);
      if (kept.back() != bends) kept.push_back(bends);
      if (static_cast<int>(kept.size()) == n + 1) {
        std::vector<Point> meeting = {start};
        for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
          const Point& a0 = pulled[static_cast<std::size_t>(kept[k])];
          const Point& a1 = pulled[static_cast<std::size_t>(kept[k]) + 1];
          const Point& b0 = pulled[static_cast<std::size_t>(kept[k + 1])];
          const Point& b1 = pulled[static_cast<std::size_t>(kept[k + 1]) + 1];
          const double d1x = a1[0] - a0[0], d1y = a1[1] - a0[1];
          const double d2x = b1[0] - b0[0], d2y = b1[1] - b0[1];
          const double cross = d1x * d2y - d1y * d2x;
          if (std::abs(cross) < 1e-12) break;
          const double t = ((b0[0] - a0[0]) * d2y - (b0[1] - a0[1]) * d2x) / cross;
          meeting.push_back({a0[0] + t * d1x, a0[1] + t * d1y});
        }
        meeting.push_back(end);
        if (static_cast<int>(meeting.size()) == n + 2) {
          for (double step : {0.5, 0.05}) {
            offer(ToDecisionVector(geometry, meeting, n), step,
                  fmt::format("n + 1 of the {} segments of the unconstrained shortest path, "
                              "meeting in free space, compass-polished on F'",
                              bends + 1));
          }
        }
      }
      // The next combination of n of the bends 1..bends.
      int k = n - 1;
      while (k >= 0 && choice[static_cast<std::size_t>(k)] == bends - (n - 1 - k)) --k;
      if (k < 0) break;
      ++choice[static_cast<std::size_t>(k)];
      for (int j = k + 1; j < n; ++j)
        choice[static_cast<std::size_t>(j)] = choice[static_cast<std::size_t>(j - 1)] + 1;
    }
  }
  if (options.progress) options.progress(bracket);

  // Lower bound 2 where the gap is still open.
  Boxes boxes;
  boxes.n = n;
  const double side = settings.first_box_cells;
  for (double y = 0; y < geometry.ny(); y += side) {
    for (double x = 0; x < geometry.nx(); x += side) {
      if (geometry.BoxTouchesFree(x, y, x + side, y + side))
        boxes.Add({x, y}, side, nullptr, nullptr);
    }
  }
  int rounds = 0;
  bool exhausted = false;
  while (!met() && !clock.Expired()) {
    if (boxes.size() > static_cast<std::size_t>(settings.max_boxes)) {
      exhausted = true;
      break;
    }
    const DpResult dp =
        BoxDp(geometry, boxes, start, end, bracket.upper_bound, options.threads, clock);
    if (!dp.complete) break;
    ++rounds;
    const double smallest =
        boxes.side.empty() ? 0.0 : *std::min_element(boxes.side.begin(), boxes.side.end());
    if (dp.lower_bound > bracket.lower_bound) {
      bracket.lower_bound = std::min(dp.lower_bound, bracket.upper_bound);
      bracket.lower_method = fmt::format(
          "branch and bound over boxes of the {} free vertices ({} rounds, {} boxes, "
          "smallest {:.3g} cells), hop-limited DP",
          n, rounds, boxes.size(), smallest);
    }
    if (!dp.chain.empty()) {
      std::vector<Point> chain = {start};
      for (std::size_t b : dp.chain) chain.push_back(boxes.Centre(b));
      chain.push_back(end);
      const double radius = 0.5 * boxes.side[dp.chain.front()];
      offer(ToDecisionVector(geometry, chain, n), std::max(radius, 1e-6),
            "centres of the best box chain of the lower bound, compass-polished on F'");
    }
    if (options.progress) options.progress(bracket);
    if (met()) break;
    // Keep the boxes that can hold a vertex of a better trajectory; split them in four.
    Boxes next;
    next.n = n;
    const std::size_t stride = static_cast<std::size_t>(n + 1);
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      bool keep = false;
      for (int i = 1; i <= n; ++i) {
        if (dp.forward[b * stride + i] + dp.backward[b * stride + i] <= bracket.upper_bound)
          keep = true;
      }
      if (!keep) continue;
      const double half = 0.5 * boxes.side[b];
      for (int corner = 0; corner < 4; ++corner) {
        const Point at = {boxes.lower[b][0] + (corner & 1) * half,
                          boxes.lower[b][1] + (corner >> 1) * half};
        if (!geometry.BoxTouchesFree(at[0], at[1], at[0] + half, at[1] + half)) continue;
        next.Add(at, half, &dp.forward[b * stride], &dp.backward[b * stride]);
      }
    }
    boxes = std::move(next);
    if (boxes.size() == 0) break;  // no box can beat the UB: LB = UB
  }
  if (boxes.size() == 0) {
    bracket.lower_bound = bracket.upper_bound;
  }
  bracket.certified = met() && !exhausted;
  return finish();
}

}  // namespace trajbench
