#include "trajbench/reference/geodesic3d.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace trajbench {
namespace {

using Point = std::array<double, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The cells of a box of n[0] x n[1] x n[2] that hold the point u (index coordinates): per axis
// floor(u), and floor(u) - 1 as well when u is an integer. Empty when u is not finite.
std::vector<std::array<int, 3>> CellsHolding(const Point& u, const std::array<int, 3>& n) {
  int lo[3], hi[3];
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(u[axis]) || u[axis] < -1.0 || u[axis] > n[axis] + 1.0) return {};
    hi[axis] = static_cast<int>(std::floor(u[axis]));
    lo[axis] = u[axis] == std::floor(u[axis]) ? hi[axis] - 1 : hi[axis];
  }
  std::vector<std::array<int, 3>> cells;
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i)
        if (i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2])
          cells.push_back({i, j, k});
  return cells;
}

// Per axis, how far (index units) u lies outside the cell interval [c, c + 1].
double Outside(double u, int c) { return std::max({0.0, c - u, u - (c + 1.0)}); }

// The cells of `grid` with indices in [lo, hi] per axis for which keep(cell) holds, as a grid
// of just that box (its offset moved, so coordinates keep their meaning); an empty box (hi <
// lo) gives an empty grid.
template <typename Keep>
CellGrid<3> Crop(const CellGrid<3>& grid, const Cell<3>& lo, const Cell<3>& hi, const Keep& keep) {
  Cell<3> size{};
  Point offset;
  for (int axis = 0; axis < 3; ++axis) {
    size[axis] = std::max(0, hi[axis] - lo[axis] + 1);
    offset[axis] = grid.offset()[axis] - lo[axis] * grid.resolution()[axis];
  }
  CellGrid<3> cropped(size, offset, grid.resolution());
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i)
        if (keep(Cell<3>{lo[0] + i, lo[1] + j, lo[2] + k})) cropped.Set(Cell<3>{i, j, k});
  return cropped;
}

// ---------------------------------------------------------------------------------------------
// Chebyshev: breadth-first king moves over bit sets.

class SubCellBits {
 public:
  SubCellBits(const CellGrid<3>& grid, int subdivision) : subdivision_(subdivision) {
    for (int axis = 0; axis < 3; ++axis) n_[axis] = grid.size()[axis] * subdivision;
    words_ = (static_cast<std::size_t>(n_[0]) + 63) / 64;
    rows_ = static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]);
    present_.assign(words_ * rows_, 0);
    std::vector<std::uint64_t> row(words_);
    for (int k = 0; k < grid.size()[2]; ++k)
      for (int j = 0; j < grid.size()[1]; ++j) {
        std::fill(row.begin(), row.end(), 0);
        for (int i = 0; i < grid.size()[0]; ++i) {
          if (!grid.Contains(Cell<3>{i, j, k})) continue;
          for (int s = 0; s < subdivision; ++s) {
            const int x = i * subdivision + s;
            row[static_cast<std::size_t>(x) / 64] |= std::uint64_t{1} << (x % 64);
          }
        }
        for (int sk = 0; sk < subdivision; ++sk)
          for (int sj = 0; sj < subdivision; ++sj)
            std::copy(row.begin(), row.end(),
                      present_.begin() + static_cast<std::ptrdiff_t>(
                                             Row(j * subdivision + sj, k * subdivision + sk)));
      }
  }

  const std::array<int, 3>& n() const { return n_; }
  std::size_t words() const { return words_; }
  std::size_t size() const { return present_.size(); }
  std::size_t Row(int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) +
            static_cast<std::size_t>(j)) *
           words_;
  }
  std::size_t Word(const std::array<int, 3>& c) const {
    return Row(c[1], c[2]) + static_cast<std::size_t>(c[0]) / 64;
  }
  static std::uint64_t Bit(const std::array<int, 3>& c) { return std::uint64_t{1} << (c[0] % 64); }
  bool Present(const std::array<int, 3>& c) const { return present_[Word(c)] & Bit(c); }
  const std::vector<std::uint64_t>& present() const { return present_; }

 private:
  int subdivision_;
  std::array<int, 3> n_{};
  std::size_t words_ = 0, rows_ = 0;
  std::vector<std::uint64_t> present_;
};

// next = the king dilation of `frontier`, restricted to present cells not yet visited; true
// when it is not empty. `scratch` is a buffer of the same size.
bool KingStep(const SubCellBits& cells, const std::vector<std::uint64_t>& frontier,
              const std::vector<std::uint64_t>& visited, std::vector<std::uint64_t>& scratch,
              std::vector<std::uint64_t>& next, int threads) {
  const std::array<int, 3>& n = cells.n();
  const std::size_t words = cells.words();
  // Along x, within each row (bits carried across words).
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) {
      const std::size_t row = cells.Row(j, k);
      for (std::size_t w = 0; w < words; ++w) {
        const std::uint64_t f = frontier[row + w];
        std::uint64_t d = f | (f << 1) | (f >> 1);
        if (w > 0) d |= frontier[row + w - 1] >> 63;
        if (w + 1 < words) d |= frontier[row + w + 1] << 63;
        scratch[row + w] = d;
      }
    }
    // Along y, then z (next holds the y-dilation for a moment).
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) {
      const std::size_t row = cells.Row(j, k);
      const std::size_t below = j > 0 ? cells.Row(j - 1, k) : row;
      const std::size_t above = j + 1 < n[1] ? cells.Row(j + 1, k) : row;
      for (std::size_t w = 0; w < words; ++w)
        next[row + w] = scratch[below + w] | scratch[row + w] | scratch[above + w];
    }
  bool any = false;
  const std::vector<std::uint64_t>& present = cells.present();
#pragma omp parallel for schedule(static) num_threads(threads) reduction(|| : any)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) {
      const std::size_t row = cells.Row(j, k);
      const std::size_t below = k > 0 ? cells.Row(j, k - 1) : row;
      const std::size_t above = k + 1 < n[2] ? cells.Row(j, k + 1) : row;
      for (std::size_t w = 0; w < words; ++w) {
        const std::uint64_t d = next[below + w] | next[row + w] | next[above + w];
        scratch[row + w] = d & present[row + w] & ~visited[row + w];
        any = any || scratch[row + w] != 0;
      }
    }
  next.swap(scratch);
  return any;
}

// ---------------------------------------------------------------------------------------------
// Euclidean: exact squared distance transforms in integers.

constexpr std::int64_t kFar = std::numeric_limits<std::int64_t>::max() / 4;
constexpr std::int32_t kFar32 = std::numeric_limits<std::int32_t>::max();

// d[q] = min_v f[v] + (q - v)^2 over the v with f[v] < kFar (kFar when there is none): the
// lower envelope of parabolas (Felzenszwalb and Huttenlocher 2012), its breakpoints kept as
// exact fractions num / den (den > 0), so no rounding decides which parabola is lowest.
void Envelope(const std::int64_t* f, std::int64_t* d, int n, std::vector<int>& v,
              std::vector<std::int64_t>& num, std::vector<std::int64_t>& den) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    while (k >= 0) {
      // Breakpoint of parabolas v[k] and q: s = (f_q + q^2 - f_v - v^2) / (2 (q - v)).
      const std::int64_t vq = v[static_cast<std::size_t>(k)];
      const std::int64_t sn = (f[q] + std::int64_t{q} * q) - (f[vq] + vq * vq);
      const std::int64_t sd = 2 * (q - vq);
      // Drop v[k] when s <= its own left breakpoint (it is never the lowest).
      if (k > 0 && sn * den[static_cast<std::size_t>(k)] <= num[static_cast<std::size_t>(k)] * sd) {
        --k;
        continue;
      }
      ++k;
      v[static_cast<std::size_t>(k)] = q;
      num[static_cast<std::size_t>(k)] = sn;
      den[static_cast<std::size_t>(k)] = sd;
      break;
    }
    if (k < 0) {
      k = 0;
      v[0] = q;
    }
  }
  if (k < 0) {
    std::fill(d, d + n, kFar);
    return;
  }
  int at = 0;
  for (int q = 0; q < n; ++q) {
    // Move right while the next parabola's breakpoint is below q: num / den < q.
    while (at < k && num[static_cast<std::size_t>(at + 1)] <
                         std::int64_t{q} * den[static_cast<std::size_t>(at + 1)])
      ++at;
    const std::int64_t vq = v[static_cast<std::size_t>(at)];
    d[q] = f[vq] + (q - vq) * (q - vq);
  }
}

class EuclideanLayers {
 public:
  EuclideanLayers(const CellGrid<3>& grid, int subdivision, int threads)
      : threads_(threads), bits_(grid, subdivision) {
    for (int axis = 0; axis < 3; ++axis) n_[axis] = grid.size()[axis] * subdivision;
    cells_ = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) *
             static_cast<std::size_t>(n_[2]);
    present_.assign(cells_, 0);
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i)
          present_[Index(i, j, k)] =
              grid.Contains(Cell<3>{i / subdivision, j / subdivision, k / subdivision});
    field_.assign(cells_, kFar32);
  }

  std::size_t Index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n_[0]) +
           static_cast<std::size_t>(i);
  }
  bool Present(const std::array<int, 3>& c) const { return present_[Index(c[0], c[1], c[2])]; }
  const std::array<int, 3>& n() const { return n_; }

  // Marks as layer `layer` the present cells with no layer yet whose box distance from a cell
  // of layer - 1 is at most `reach` cells (squared: reach2) and that a walk of `king_steps`
  // king moves through present cells reaches from one; true when there is one.
  bool Step(std::vector<std::int16_t>& layer_of, int layer, double reach2, int king_steps) {
    KingBall(layer_of, layer - 1, king_steps);
    // Seeds: the king dilation of layer - 1 (the box distance of cells with index offset delta
    // is the distance from delta to {-1, 0, 1}^3).
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i) {
          bool near = false;
          for (int dk = -1; dk <= 1 && !near; ++dk)
            for (int dj = -1; dj <= 1 && !near; ++dj)
              for (int di = -1; di <= 1 && !near; ++di) {
                const int a = i + di, b = j + dj, c = k + dk;
                if (a < 0 || b < 0 || c < 0 || a >= n_[0] || b >= n_[1] || c >= n_[2]) continue;
                near = layer_of[Index(a, b, c)] == layer - 1;
              }
          field_[Index(i, j, k)] = near ? 0 : kFar32;
        }
    // The squared distance transform, axis by axis.
    for (int axis = 0; axis < 3; ++axis) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      const int length = n_[axis];
#pragma omp parallel num_threads(threads_)
      {
        std::vector<std::int64_t> in(static_cast<std::size_t>(length)),
            out(static_cast<std::size_t>(length)), num(static_cast<std::size_t>(length) + 1),
            den(static_cast<std::size_t>(length) + 1);
        std::vector<int> v(static_cast<std::size_t>(length));
#pragma omp for schedule(static)
        for (int p2 = 0; p2 < n_[a2]; ++p2)
          for (int p1 = 0; p1 < n_[a1]; ++p1) {
            std::array<int, 3> c{};
            c[a1] = p1;
            c[a2] = p2;
            for (int q = 0; q < length; ++q) {
              c[axis] = q;
              const std::int32_t f = field_[Index(c[0], c[1], c[2])];
              in[static_cast<std::size_t>(q)] = f == kFar32 ? kFar : f;
            }
            Envelope(in.data(), out.data(), length, v, num, den);
            for (int q = 0; q < length; ++q) {
              c[axis] = q;
              const std::int64_t d = out[static_cast<std::size_t>(q)];
              field_[Index(c[0], c[1], c[2])] = d >= kFar32 ? kFar32 : static_cast<std::int32_t>(d);
            }
          }
      }
    }
    bool any = false;
#pragma omp parallel for schedule(static) num_threads(threads_) reduction(|| : any)
    for (std::size_t at = 0; at < cells_; ++at) {
      if (!present_[at] || layer_of[at] >= 0) continue;
      if (static_cast<double>(field_[at]) <= reach2 && InBall(at)) {
        layer_of[at] = static_cast<std::int16_t>(layer);
        any = true;
      }
    }
    return any;
  }

 private:
  // ball_ = the cells that at most `steps` king moves through present cells reach from a cell
  // of layer `from`.
  void KingBall(const std::vector<std::int16_t>& layer_of, int from, int steps) {
    frontier_.assign(bits_.size(), 0);
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j)
        for (int i = 0; i < n_[0]; ++i)
          if (layer_of[Index(i, j, k)] == from) {
            const std::array<int, 3> c{i, j, k};
            frontier_[bits_.Word(c)] |= SubCellBits::Bit(c);
          }
    GrowBall(steps);
  }

 public:
  // ball_ = the cells that at most `steps` king moves through present cells reach from one of
  // `seeds` (present ones).
  void KingBall(const std::vector<std::array<int, 3>>& seeds, int steps) {
    frontier_.assign(bits_.size(), 0);
    for (const auto& c : seeds)
      if (Present(c)) frontier_[bits_.Word(c)] |= SubCellBits::Bit(c);
    GrowBall(steps);
  }
  bool InBall(std::size_t at) const {
    const int i = static_cast<int>(at % static_cast<std::size_t>(n_[0]));
    const std::size_t row = at / static_cast<std::size_t>(n_[0]);
    const int j = static_cast<int>(row % static_cast<std::size_t>(n_[1]));
    const int k = static_cast<int>(row / static_cast<std::size_t>(n_[1]));
    const std::array<int, 3> c{i, j, k};
    return ball_[bits_.Word(c)] & SubCellBits::Bit(c);
  }

 private:
  void GrowBall(int steps) {
    const std::size_t words = bits_.size();
    ball_ = frontier_;
    next_.assign(words, 0);
    scratch_.assign(words, 0);
    for (int step = 0; step < steps; ++step) {
      if (!KingStep(bits_, frontier_, ball_, scratch_, next_, threads_)) break;
      frontier_.swap(next_);
      for (std::size_t w = 0; w < words; ++w) ball_[w] |= frontier_[w];
    }
  }

  int threads_;
  std::array<int, 3> n_{};
  std::size_t cells_ = 0;
  std::vector<std::uint8_t> present_;
  std::vector<std::int32_t> field_;  // squared distances; kFar32: none (sides < 2^15 sub-cells)
  SubCellBits bits_;                 // the same present cells, as bit sets for the king walk
  std::vector<std::uint64_t> frontier_, ball_, next_, scratch_;
};

}  // namespace

double ChebyshevPathBound(const CellGrid<3>& grid, const std::array<double, 3>& start,
                          const std::array<double, 3>& end, int subdivision,
                          GeodesicClock::time_point deadline, int threads) {
  subdivision = std::max(1, subdivision);
  const SubCellBits cells(grid, subdivision);
  Point u_start, u_end, side;
  double h = kInf;
  for (int axis = 0; axis < 3; ++axis) {
    u_start[axis] = grid.ToGrid(axis, start[axis]) * subdivision;
    u_end[axis] = grid.ToGrid(axis, end[axis]) * subdivision;
    side[axis] = grid.resolution()[axis] / subdivision;
    h = std::min(h, side[axis]);
  }
  // Targets: the present sub-cells within L_inf distance h of the end (index offsets of at
  // most one from the end's own, since every side is >= h), with that distance.
  struct Target {
    std::array<int, 3> cell;
    double distance;
  };
  std::vector<Target> targets;
  {
    int lo[3], hi[3];
    for (int axis = 0; axis < 3; ++axis) {
      if (!std::isfinite(u_end[axis])) return kInf;
      const double f = std::floor(u_end[axis]);
      if (f < -2.0 || f > cells.n()[axis] + 2.0) return kInf;  // the end is outside the grid
      lo[axis] = static_cast<int>(f) - 1;
      hi[axis] = static_cast<int>(f) + 1;
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const std::array<int, 3> c{i, j, k};
          bool inside = true;
          for (int axis = 0; axis < 3; ++axis)
            inside = inside && c[axis] >= 0 && c[axis] < cells.n()[axis];
          if (!inside || !cells.Present(c)) continue;
          double distance = 0.0;
          for (int axis = 0; axis < 3; ++axis)
            distance = std::max(distance, Outside(u_end[axis], c[axis]) * side[axis]);
          if (distance <= h) targets.push_back({c, distance});
        }
  }
  std::vector<std::uint64_t> visited(cells.size(), 0), frontier(cells.size(), 0),
      next(cells.size(), 0), scratch(cells.size(), 0);
  for (const auto& c : CellsHolding(u_start, cells.n())) {
    if (!cells.Present(c)) continue;
    frontier[cells.Word(c)] |= SubCellBits::Bit(c);
    visited[cells.Word(c)] |= SubCellBits::Bit(c);
  }
  double best = kInf;
  const auto check = [&](const std::vector<std::uint64_t>& layer, int d) {
    for (const Target& t : targets)
      if (layer[cells.Word(t.cell)] & SubCellBits::Bit(t.cell))
        best = std::min(best, h * d + t.distance);
  };
  check(frontier, 0);
  for (int d = 1;; ++d) {
    if (h * d >= best) break;  // every later candidate is at least h d
    if (GeodesicClock::now() > deadline) return std::min(best, h * d);
    if (!KingStep(cells, frontier, visited, scratch, next, threads)) break;
    frontier.swap(next);
    for (std::size_t w = 0; w < visited.size(); ++w) visited[w] |= frontier[w];
    check(frontier, d);
  }
  return best;
}

double EuclideanPathBound(const CellGrid<3>& grid, const std::array<double, 3>& start,
                          const std::array<double, 3>& end, double hop, int subdivision,
                          GeodesicClock::time_point deadline, int threads) {
  subdivision = std::max(1, subdivision);
  double straight = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    straight += (end[axis] - start[axis]) * (end[axis] - start[axis]);
  straight = std::sqrt(straight);
  if (grid.resolution()[1] != grid.resolution()[0] ||
      grid.resolution()[2] != grid.resolution()[0] || !(hop > 0.0))
    return straight;
  const double r = grid.resolution()[0] / subdivision;  // the side of a sub-cell
  EuclideanLayers layers(grid, subdivision, threads);
  Point u_start, u_end;
  for (int axis = 0; axis < 3; ++axis) {
    u_start[axis] = grid.ToGrid(axis, start[axis]) * subdivision;
    u_end[axis] = grid.ToGrid(axis, end[axis]) * subdivision;
    if (!std::isfinite(u_start[axis]) || !std::isfinite(u_end[axis])) return kInf;
  }
  const double reach = hop / r;  // in cells
  // Widened by a hair: a larger reach only adds hops, which only lowers the bound.
  const double reach2 = reach * reach * (1 + 1e-12) + 1e-9;
  // A piece of L_2-length hop is at most hop long in L_inf too, so a walk of king moves through
  // present cells, one per sub-cell side of its L_inf-arclength, follows it from the cell of its
  // first point to the cell of its last: a hop cannot leap over a blocked region, however thin.
  // Two moves more than the pieces need (a point on a cell face is held by either cell).
  const int king_steps = static_cast<int>(std::ceil(reach)) + 2;
  // Targets: the present cells within hop of the end, with that distance, that the last piece's
  // king walk reaches from the end.
  struct Target {
    std::size_t index;
    double distance;
  };
  std::vector<Target> targets;
  layers.KingBall(CellsHolding(u_end, layers.n()), king_steps);
  {
    int lo[3], hi[3];
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::max(0, static_cast<int>(std::floor(u_end[axis] - reach)) - 1);
      hi[axis] =
          std::min(layers.n()[axis] - 1, static_cast<int>(std::ceil(u_end[axis] + reach)) + 1);
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          if (!layers.Present({i, j, k})) continue;
          const double di = Outside(u_end[0], i), dj = Outside(u_end[1], j),
                       dk = Outside(u_end[2], k);
          const double distance = r * std::sqrt(di * di + dj * dj + dk * dk);
          if (distance <= hop && layers.InBall(layers.Index(i, j, k)))
            targets.push_back({layers.Index(i, j, k), distance});
        }
  }
  std::vector<std::int16_t> layer_of(
      static_cast<std::size_t>(layers.n()[0]) * layers.n()[1] * layers.n()[2], -1);
  bool any = false;
  for (const auto& c : CellsHolding(u_start, layers.n())) {
    if (!layers.Present(c)) continue;
    layer_of[layers.Index(c[0], c[1], c[2])] = 0;
    any = true;
  }
  if (!any) return kInf;
  double best = kInf;
  const auto check = [&](int d) {
    for (const Target& t : targets)
      if (layer_of[t.index] == d) best = std::min(best, hop * d + t.distance);
  };
  check(0);
  for (int d = 1;; ++d) {
    if (hop * d >= best) break;
    // Cut by the deadline or past the layers an int16 counts: the layers done prove hop d.
    if (GeodesicClock::now() > deadline || d > std::numeric_limits<std::int16_t>::max())
      return std::max(straight, std::min(best, hop * d));
    if (!layers.Step(layer_of, d, reach2, king_steps)) break;
    check(d);
  }
  return std::isinf(best) ? best : std::max(best, straight);
}

CellGrid<3> EllipsoidCells(const CellGrid<3>& grid, const std::array<double, 3>& start,
                           const std::array<double, 3>& end, double length) {
  Point middle, axis_unit;
  double focal = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    middle[axis] = 0.5 * (start[axis] + end[axis]);
    axis_unit[axis] = end[axis] - start[axis];
    focal += axis_unit[axis] * axis_unit[axis];
  }
  focal = std::sqrt(focal);
  const double a = 0.5 * length;                                            // semi-major axis
  const double b = std::sqrt(std::max(0.0, a * a - 0.25 * focal * focal));  // semi-minor
  double half_diagonal = 0.0;
  Cell<3> lo{}, hi{};
  for (int axis = 0; axis < 3; ++axis) {
    const double u = focal > 0.0 ? axis_unit[axis] / focal : 0.0;
    const double extent = std::sqrt(a * a * u * u + b * b * (1.0 - u * u));
    const double r = grid.resolution()[axis];
    half_diagonal += 0.25 * r * r;
    lo[axis] =
        std::max(0, static_cast<int>(std::floor(grid.ToGrid(axis, middle[axis] - extent))) - 1);
    hi[axis] = std::min(grid.size()[axis] - 1,
                        static_cast<int>(std::floor(grid.ToGrid(axis, middle[axis] + extent))) + 1);
  }
  half_diagonal = std::sqrt(half_diagonal);
  return Crop(grid, lo, hi, [&](const Cell<3>& source) {
    if (!grid.Contains(source)) return false;
    Point centre;
    double to_start = 0.0, to_end = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      centre[axis] = grid.CellCentre(axis, source[axis]);
      to_start += (centre[axis] - start[axis]) * (centre[axis] - start[axis]);
      to_end += (centre[axis] - end[axis]) * (centre[axis] - end[axis]);
    }
    to_start = std::sqrt(to_start), to_end = std::sqrt(to_end);
    // f(p) = |p - start| + |p - end| is convex, so over the cell f(p) >= f(c) + g (p - c)
    // with g its gradient at the centre c: at least f(c) - sum_j |g_j| (half side j), which
    // near the major axis (g small) is much closer to f's least value than f(c) minus the
    // cell's diagonal (which bounds it too).
    double least = to_start + to_end - 2.0 * half_diagonal;
    if (to_start > 0.0 && to_end > 0.0) {
      double slope = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double g =
            (centre[axis] - start[axis]) / to_start + (centre[axis] - end[axis]) / to_end;
        slope += std::abs(g) * 0.5 * grid.resolution()[axis];
      }
      least = std::max(least, to_start + to_end - slope);
    } else {
      least = -kInf;  // the cell holds the start or the end
    }
    return least <= length;
  });
}

namespace {

constexpr std::int32_t kUnreached = std::numeric_limits<std::int32_t>::max();

// depth[g] = the least breadth-first king distance over present sub-cells, from the sub-cells
// holding `from`, of a sub-cell of grid cell g, for the depths up to `most` (kUnreached
// beyond); false when the deadline cut the walk.
bool CellDepths(const SubCellBits& cells, const CellGrid<3>& grid, const Point& from,
                int subdivision, int most, GeodesicClock::time_point deadline, int threads,
                std::vector<std::int32_t>& depth) {
  const std::array<int, 3>& n = cells.n();
  depth.assign(static_cast<std::size_t>(grid.size()[0]) * grid.size()[1] * grid.size()[2],
               kUnreached);
  std::vector<std::uint64_t> visited(cells.size(), 0), frontier(cells.size(), 0),
      next(cells.size(), 0), scratch(cells.size(), 0);
  for (const auto& c : CellsHolding(from, n)) {
    if (!cells.Present(c)) continue;
    frontier[cells.Word(c)] |= SubCellBits::Bit(c);
    visited[cells.Word(c)] |= SubCellBits::Bit(c);
  }
  const auto record = [&](int d) {
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j) {
        const std::size_t row = cells.Row(j, k);
        for (std::size_t w = 0; w < cells.words(); ++w) {
          for (std::uint64_t bits = frontier[row + w]; bits != 0; bits &= bits - 1) {
            const int i = static_cast<int>(w * 64) + std::countr_zero(bits);
            const std::size_t g = (static_cast<std::size_t>(k / subdivision) * grid.size()[1] +
                                   static_cast<std::size_t>(j / subdivision)) *
                                      grid.size()[0] +
                                  static_cast<std::size_t>(i / subdivision);
            depth[g] = std::min(depth[g], d);
          }
        }
      }
  };
  record(0);
  for (int d = 1; d <= most; ++d) {
    if (GeodesicClock::now() > deadline) return false;
    if (!KingStep(cells, frontier, visited, scratch, next, threads)) break;
    frontier.swap(next);
    for (std::size_t w = 0; w < visited.size(); ++w) visited[w] |= frontier[w];
    record(d);
  }
  return true;
}

}  // namespace

CellGrid<3> ChebyshevCorridor(const CellGrid<3>& grid, const std::array<double, 3>& start,
                              const std::array<double, 3>& end, double length, int subdivision,
                              GeodesicClock::time_point deadline, int threads) {
  subdivision = std::max(1, subdivision);
  if (!std::isfinite(length)) return grid;
  const SubCellBits cells(grid, subdivision);
  Point u_start, u_end;
  double h = kInf;
  for (int axis = 0; axis < 3; ++axis) {
    u_start[axis] = grid.ToGrid(axis, start[axis]) * subdivision;
    u_end[axis] = grid.ToGrid(axis, end[axis]) * subdivision;
    h = std::min(h, grid.resolution()[axis] / subdivision);
  }
  // A point p at L_inf-arclength L from the start: cut there every h, the walk's argument puts
  // the last cut point in a sub-cell of depth <= floor(L / h), p in a king neighbour of it, and
  // any other sub-cell holding p shares p with that one: depth <= L / h + 2 for every sub-cell
  // holding p, and the same from the end. So every cell holding a point of the path has a
  // sub-cell of start depth Ds and one of end depth De with Ds + De <= length / h + 4.
  const double limit = length / h + 4.0 + 1e-9;
  const int most = static_cast<int>(std::min(limit, 1e9));
  std::vector<std::int32_t> from_start, from_end;
  if (!CellDepths(cells, grid, u_start, subdivision, most, deadline, threads, from_start) ||
      !CellDepths(cells, grid, u_end, subdivision, most, deadline, threads, from_end))
    return grid;
  Cell<3> lo = grid.size(), hi{-1, -1, -1};
  const auto kept = [&](const Cell<3>& c) {
    const std::size_t g =
        (static_cast<std::size_t>(c[2]) * grid.size()[1] + static_cast<std::size_t>(c[1])) *
            grid.size()[0] +
        static_cast<std::size_t>(c[0]);
    return from_start[g] != kUnreached && from_end[g] != kUnreached &&
           static_cast<double>(from_start[g]) + from_end[g] <= limit;
  };
  for (int k = 0; k < grid.size()[2]; ++k)
    for (int j = 0; j < grid.size()[1]; ++j)
      for (int i = 0; i < grid.size()[0]; ++i)
        if (kept(Cell<3>{i, j, k})) {
          const Cell<3> c{i, j, k};
          for (int axis = 0; axis < 3; ++axis) {
            lo[axis] = std::min(lo[axis], c[axis]);
            hi[axis] = std::max(hi[axis], c[axis]);
          }
        }
  for (int axis = 0; axis < 3; ++axis)
    if (hi[axis] < lo[axis]) lo[axis] = hi[axis] = 0;  // nothing kept: one cell, not kept
  return Crop(grid, lo, hi, kept);
}

}  // namespace trajbench
