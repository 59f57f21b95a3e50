#include "trajbench/problems/trajectory_problem.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>

#include "trajbench/core/error.h"
#include "trajbench/problems/detail/segment_cells.h"
#include "trajbench/problems/detail/segment_rows.h"

namespace trajbench {
namespace {

constexpr double kMaxGridCoordinate = 1 << 30;  // cell indices stay well inside an int
// WalkInside samples a segment when at least 1 / kSparseBox of its box's cells are outside (or
// the box is not counted), and tries a cover when fewer are (or the box is not counted).
constexpr std::int64_t kSparseBox = 4;
// The cover halves a segment at most this many times (pieces down to 1 / 2^depth of it); a
// sparse box's cover in 2D at most kSparseCoverDepth times: there the walk reads the clearance
// ahead in its orthant and is quick enough that only a shallow cover pays, and only where it
// often decides (CoverRecord; measured on the paper's trials; docs/performance.md).
constexpr int kCoverDepth = 7;
template <int Dim>
constexpr int kSparseCoverDepth = Dim == 2 ? 3 : kCoverDepth;

template <int Dim>
struct SegmentLengths {
  double chebyshev = 0.0;
  double euclidean = 0.0;
};

template <int Dim>
SegmentLengths<Dim> Lengths(const std::array<double, Dim>& from,
                            const std::array<double, Dim>& to) {
  SegmentLengths<Dim> lengths;
  double squares = 0.0;
  for (int axis = 0; axis < Dim; ++axis) {
    const double difference = std::abs(to[axis] - from[axis]);
    lengths.chebyshev = std::max(lengths.chebyshev, difference);
    squares += difference * difference;
  }
  lengths.euclidean = std::sqrt(squares);
  return lengths;
}

// Marks for the verdict memos: one per task built in this process, never reused, so a memo
// entry of a destroyed task cannot be taken for one of a new task at the same address.
std::atomic<std::uint64_t> g_next_memo_owner{1};

// A thread's memo of segment verdicts: a direct-mapped table keyed by the task's mark and the
// exact bits of both ends in grid coordinates, of which the verdict is a pure function. A hit
// returns the verdict the walk returned for those very bits; a miss walks and overwrites the
// slot. So the memo changes the work, never a value. A fixed array in thread-local storage
// (zero = empty, marks start at 1): no allocation, no locking, and the same values for any
// thread count or schedule. 2^13 slots (320 KiB in 2D, 448 KiB in 3D) hold the live segments
// of a few thousand individuals; measured on the GA (docs/performance.md).
template <int Dim>
struct VerdictMemo {
  static constexpr int kSlotBits = 13;
  struct Slot {
    std::uint64_t tag = 0;  // 2 x mark + verdict (1 inside), 0 when empty
    std::array<std::uint64_t, 2 * Dim> ends{};
  };
  std::array<Slot, std::size_t{1} << kSlotBits> slots{};

  static std::array<std::uint64_t, 2 * Dim> Ends(const std::array<double, Dim>& from,
                                                 const std::array<double, Dim>& to) {
    std::array<std::uint64_t, 2 * Dim> ends;
    for (int axis = 0; axis < Dim; ++axis) {
      ends[axis] = std::bit_cast<std::uint64_t>(from[axis]);
      ends[Dim + axis] = std::bit_cast<std::uint64_t>(to[axis]);
    }
    return ends;
  }
  static std::size_t SlotOf(std::uint64_t owner, const std::array<std::uint64_t, 2 * Dim>& ends) {
    // Independent multiplications by odd constants (they pipeline), then a fold: the high bits
    // depend on every bit of every end.
    constexpr std::uint64_t kOdd[6] = {0x9e3779b97f4a7c15, 0xc2b2ae3d27d4eb4f, 0x165667b19e3779f9,
                                       0xd6e8feb86659fd93, 0xff51afd7ed558ccd, 0xc4ceb9fe1a85ec53};
    std::uint64_t hash = owner * 0x94d049bb133111eb;
    for (int k = 0; k < 2 * Dim; ++k) hash += (ends[k] ^ (ends[k] >> 29)) * kOdd[k];
    hash ^= hash >> 31;
    return static_cast<std::size_t>((hash * 0xbf58476d1ce4e5b9) >> (64 - kSlotBits));
  }
};

template <int Dim>
VerdictMemo<Dim>& ThreadMemo() {
  thread_local VerdictMemo<Dim> memo;
  return memo;
}

// The box of cells c with ceil(min - margin) - 1 <= c <= floor(max + margin) per axis, min and
// max over the two points a and b.
template <int Dim>
void PieceBox(const std::array<double, Dim>& a, const std::array<double, Dim>& b, double margin,
              Cell<Dim>& lower, Cell<Dim>& upper) {
  for (int axis = 0; axis < Dim; ++axis) {
    const double low = std::min(a[axis], b[axis]) - margin;
    const double high = std::max(a[axis], b[axis]) + margin;
    lower[axis] = -FloorToInt(-low) - 1;  // ceil(low) - 1
    upper[axis] = FloorToInt(high);
  }
}

// WalkInside's acceptance by cover, with the proof that it is exact. Let x(t) = from + t (to -
// from), 0 <= t <= 1, be the exact segment between the two computed ends. Every cell that the
// walk (TraverseSegment) visits is visited at an event whose computed time t_c lies in [0, 1],
// and on each axis its span [c, c + 1] comes within 2^-20 of x(t_c): on a moving axis the
// current index is the one reached after the crossings whose computed times are <= t_c and
// before those whose times are > t_c; a cell behind a crossing shares the boundary crossed at
// t_c; and a computed crossing time (b - from) / delta is within a relative 3 * 2^-53 of the
// exact one, which moves x(t) by at most 3 * 2^-53 |b - from| < 2^-20 (coordinates below
// 2^30). A still axis gives floor(from), or from - 1 and from when it is an integer. Now cut
// [0, 1] at t_0 = 0 < t_1 < ... < t_k = 1: t_c lies in some [t_i, t_(i+1)], where each axis of
// x(t_c) lies between those of x(t_i) and x(t_(i+1)), and the computed point from + t_i delta
// is within 2^-21 of x(t_i). So every cell of B lies in some piece's PieceBox with a margin of
// kSampleMargin = 2^-16 (more than 2^-20 + 2^-21 and the rounding of adding it), and when no
// piece's box holds a cell outside, B is inside: the walk's verdict. Pieces are halves of
// halves (parameters k / 2^j, exact), and each cut point is also a sample (CellHoldingSample,
// from + t delta as CellAtParameter computes it): a sample cell outside is the walk's verdict
// false. Whatever the outcome, only the work depends on it.
enum class Cover { kInside, kOutside, kUnknown };  // kUnknown: the walk decides

// Whether the cover of a sparse box is worth trying, from this thread's recent record on the
// task: the share of the last few dozen such covers that decided (fixed point, 1 << 16 = all),
// updated after each cover. A workload whose segments pass obstacles' corners closely (a swarm
// converging on the maze) leaves most covers undecided and walks anyway; there the cover is tried
// only every kCoverRetry-th time, to notice when the candidates change. The record steers only the
// work: every path returns the walk's own verdict, so values do not depend on it (nor on threads).
template <int Dim>
struct CoverRecord {
  static constexpr std::uint32_t kFull = 1u << 16;
  // Decided at least this often (see kSparseCoverDepth for 2D's).
  static constexpr std::uint32_t kWorthIt = Dim == 2 ? kFull / 2 : kFull / 4;
  static constexpr std::uint32_t kCoverRetry = 16;
  std::uint32_t decided = kFull;  // start by trying
  std::uint32_t skipped = 0;

  bool Try() {
    if (decided >= kWorthIt || ++skipped >= kCoverRetry) return skipped = 0, true;
    return false;
  }
  void Note(bool was_decided) {  // an average over about the last 32 covers
    decided = decided - (decided >> 5) + (was_decided ? kFull >> 5 : 0);
  }
};

// This thread's record for the task marked `owner` (the memo's mark): a new task starts afresh.
template <int Dim>
CoverRecord<Dim>& ThreadCoverRecord(std::uint64_t owner) {
  thread_local CoverRecord<Dim> record;
  thread_local std::uint64_t record_owner = 0;
  if (record_owner != owner) record = CoverRecord<Dim>{}, record_owner = owner;
  return record;
}

template <int Dim>
struct SegmentCover {
  const ClearanceGrid<Dim>& clearance;
  const CellGrid<Dim>& workspace;
  const std::array<double, Dim>& from;
  const std::array<double, Dim>& delta;  // to - from

  // The piece between the points a and b at parameters t_a < t_b: its box, else its halves.
  Cover Piece(const std::array<double, Dim>& a, const std::array<double, Dim>& b, double t_a,
              double t_b, int halvings) const {
    Cell<Dim> lower, upper;
    PieceBox<Dim>(a, b, kSampleMargin, lower, upper);
    if (clearance.BoxOutside(lower, upper) == 0) return Cover::kInside;
    return halvings > 0 ? Halves(a, b, t_a, t_b, halvings - 1) : Cover::kUnknown;
  }
  // The cut point's sample, then the two halves, the first one first; a half that is not
  // covered ends the cover (the walk is usually quicker than more halvings then).
  Cover Halves(const std::array<double, Dim>& a, const std::array<double, Dim>& b, double t_a,
               double t_b, int halvings) const {
    const double t_m = 0.5 * (t_a + t_b);
    std::array<double, Dim> m;
    for (int axis = 0; axis < Dim; ++axis) m[axis] = from[axis] + t_m * delta[axis];
    Cell<Dim> cell;
    if (CellHoldingSample<Dim>(m, cell) && !workspace.Contains(cell)) return Cover::kOutside;
    const Cover first = Piece(a, m, t_a, t_m, halvings);
    if (first != Cover::kInside) return first;
    return Piece(m, b, t_m, t_b, halvings);
  }
};

}  // namespace

template <int Dim>
GridTrajectoryProblem<Dim>::GridTrajectoryProblem(std::string name, CellGrid<Dim> workspace,
                                                  const Point& start, const Point& end,
                                                  int free_vertices, const CostWeights& weights,
                                                  Bounds bounds, std::string unit)
    : TrajectoryProblem(std::move(name), std::move(bounds)),
      workspace_(std::move(workspace)),
      clearance_(workspace_),
      orthant_clearance_(kOrthantClearance ? OrthantClearance<Dim>(workspace_)
                                           : OrthantClearance<Dim>{}),
      outside_boxes_(workspace_),
      start_(start),
      end_(end),
      start_vector_(start.begin(), start.end()),
      end_vector_(end.begin(), end.end()),
      free_vertices_(free_vertices),
      weights_(weights),
      unit_(std::move(unit)) {
  memo_owner_ = g_next_memo_owner.fetch_add(1, std::memory_order_relaxed);
  if (free_vertices < 1 || dimension() != free_vertices * Dim) {
    throw InputError(fmt::format("{}: {} free vertices of {} coordinates need {} bounds, got {}",
                                 this->name(), free_vertices, Dim, free_vertices * Dim,
                                 dimension()));
  }
  space_box_.lower.assign(this->bounds().lower.begin(), this->bounds().lower.begin() + Dim);
  space_box_.upper.assign(this->bounds().upper.begin(), this->bounds().upper.begin() + Dim);
  for (int axis = 0; axis < Dim; ++axis) {
    int exponent = 0;
    const double mantissa = std::frexp(workspace_.resolution()[axis], &exponent);
    // 2^(exponent - 1), its inverse a normal double too: the product rounds as the quotient.
    if (mantissa == 0.5 && std::abs(exponent) < 1000)
      grid_scale_[axis] = std::ldexp(1.0, 1 - exponent);
  }
}

template <int Dim>
typename GridTrajectoryProblem<Dim>::Point GridTrajectoryProblem<Dim>::Vertex(
    std::span<const double> x, int i) const {
  if (i == 0) return start_;
  if (i == free_vertices_ + 1) return end_;
  Point vertex;
  for (int axis = 0; axis < Dim; ++axis)
    vertex[axis] = x[static_cast<std::size_t>((i - 1) * Dim + axis)];
  return vertex;
}

template <int Dim>
bool GridTrajectoryProblem<Dim>::ToGrid(const Point& q, Point& u) const {
  for (int axis = 0; axis < Dim; ++axis) {
    // CellGrid::ToGrid's (q + k) / Delta, as a multiplication where that is exact.
    u[axis] = grid_scale_[axis] != 0.0 ? (q[axis] + workspace_.offset()[axis]) * grid_scale_[axis]
                                       : workspace_.ToGrid(axis, q[axis]);
    if (!(std::abs(u[axis]) < kMaxGridCoordinate)) return false;  // also false for NaN
  }
  return true;
}

template <int Dim>
bool GridTrajectoryProblem<Dim>::SegmentInside(const Point& from, const Point& to) const {
  Point u_from, u_to;
  return ToGrid(from, u_from) && ToGrid(to, u_to) && GridSegmentInside(u_from, u_to);
}

template <int Dim>
bool GridTrajectoryProblem<Dim>::GridSegmentInside(const Point& u_from, const Point& u_to) const {
  // The far end's cell first: a cheap refusal of most segments that end outside.
  Cell<Dim> last;
  for (int axis = 0; axis < Dim; ++axis) last[axis] = FloorToInt(u_to[axis]);
  return workspace_.Contains(last) && WalkInside(u_from, u_to);
}

template <int Dim>
bool GridTrajectoryProblem<Dim>::WalkInside(const Point& u_from, const Point& u_to) const {
  // Every cell of B lies in the box of cells c with ceil(min) - 1 <= c <= floor(max) per axis
  // (a closed cell [c, c + 1] meets the segment only where their spans on each axis meet):
  // when that box holds no cell outside the workspace, B is inside, which is what the walk
  // would find. Most segments of good trajectories pass so, with no walk at all.
  Cell<Dim> lower, upper;
  PieceBox<Dim>(u_from, u_to, 0.0, lower, upper);
  const int outside = clearance_.BoxOutside(lower, upper);  // -1: not counted
  if (outside == 0) return true;
  const auto walk = [&] {
    // The walk steps over cells that the clearance grids show to be inside (segment_cells.h):
    // the answer is that of testing every cell of B, with fewer tests. A segment that moves on
    // every axis reads the clearance ahead in its orthant (larger promises), others the ball's.
    if constexpr (kOrthantClearance) {
      unsigned orthant = 0;
      bool moves = true;
      for (int axis = 0; axis < Dim; ++axis) {
        moves = moves && u_to[axis] != u_from[axis];
        if (u_to[axis] < u_from[axis]) orthant |= 1u << axis;
      }
      if (moves) {
        return WalkSegment<Dim>(u_from, u_to, [this, orthant](const Cell<Dim>& cell) {
          return orthant_clearance_.Radius(orthant, cell);
        });
      }
    }
    return WalkSegment<Dim>(u_from, u_to,
                            [this](const Cell<Dim>& cell) { return clearance_.Radius(cell); });
  };
  // A box reaching outside the grid means an end on or beyond its edge (ceil(low) - 1 < 0
  // only for low <= 0, floor(high) >= size only for high >= size): a cell of B at that end
  // lies outside the grid and the walk refuses. Samples and a cover would only delay it
  // (clamped candidates, as PSO's, have vertices on the edge).
  for (int axis = 0; axis < Dim; ++axis)
    if (lower[axis] < 0 || upper[axis] >= workspace_.size()[axis]) return walk();
  // Where the cells outside are a few boxes (the maze's rectangles), B is inside exactly when it
  // meets none of those near the segment: a few divisions per such box, however long the
  // segment and however closely it passes their corners.
  const auto to_minus_from = [&] {
    Point delta;
    for (int axis = 0; axis < Dim; ++axis) delta[axis] = u_to[axis] - u_from[axis];
    return delta;
  };
  if (outside_boxes_.kept()) {
    const Point delta = to_minus_from();
    return !outside_boxes_.AnyOverlap(lower, upper,
                                      [&](const Cell<Dim>& low, const Cell<Dim>& high) {
                                        return SegmentMeetsBox<Dim>(u_from, delta, low, high);
                                      });
  }
  // Where many cells of the box are outside, an early refusal: the cells at t = k / 8 (1/2,
  // 1/4 and 3/4 first) are cells the walk itself visits (CellAtParameter), so one of them
  // outside is its verdict. Most segments of uniform candidates that leave the workspace do so
  // over a stretch that one of them lands in, and are refused in a few loads instead of a walk
  // to their first outside cell. Where few are (a good segment passing an obstacle's corner),
  // the samples would rarely land in one, but the boxes of the segment's halves, or of their
  // halves, are often free: an acceptance by cover (SegmentCover). A box too large to count
  // gets both. (Only the work depends on these choices.)
  std::int64_t box_cells = 1;
  for (int axis = 0; axis < Dim; ++axis) box_cells *= upper[axis] - lower[axis] + 1;
  const bool dense = outside < 0 || outside * kSparseBox >= box_cells;
  if (dense) {
    static constexpr double kSamples[] = {0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875};
    for (const double t : kSamples) {
      Cell<Dim> cell;
      if (CellAtParameter<Dim>(u_from, u_to, t, cell) && !workspace_.Contains(cell)) return false;
    }
  }
  // In 2D, a segment of up to kMostRows rows is decided by its rows of the minor axis, one load
  // a row (detail/segment_rows.h): a segment along the workspace's curved edge, which the walk
  // steps along a cell or two at a time. After the samples, which refuse most long segments of
  // uniform candidates for less.
  if constexpr (Dim == 2) {
    const RowVerdict rows = SegmentRows(clearance_, u_from, u_to, lower, upper);
    if (rows != RowVerdict::kUnknown) return rows == RowVerdict::kInside;
  }
  const auto cover = [&](int depth) {
    const Point delta = to_minus_from();
    const SegmentCover<Dim> pieces{clearance_, workspace_, u_from, delta};
    return pieces.Halves(u_from, u_to, 0.0, 1.0, depth - 1);
  };
  // A box too large to count always gets a cover (its walk is long); a sparse one when this
  // thread's record on this task says covers of sparse boxes often decide (a dense, counted
  // box goes to the walk without the record).
  Cover verdict = Cover::kUnknown;
  if (outside < 0) {
    verdict = cover(kCoverDepth);
  } else if (!dense) {
    CoverRecord<Dim>& record = ThreadCoverRecord<Dim>(memo_owner_);
    if (record.Try()) {
      verdict = cover(kSparseCoverDepth<Dim>);
      record.Note(verdict != Cover::kUnknown);
    }
  }
  if (verdict != Cover::kUnknown) return verdict == Cover::kInside;
  return walk();
}

template <int Dim>
std::int64_t GridTrajectoryProblem<Dim>::CountSegmentCells(const Point& from, const Point& to,
                                                           bool* inside) const {
  Point u_from, u_to;
  if (!ToGrid(from, u_from) || !ToGrid(to, u_to)) {
    if (inside) *inside = false;
    return 0;
  }
  std::int64_t cells = 0;
  bool all_inside = true;
  TraverseSegment<Dim>(u_from, u_to, [&](const Cell<Dim>& cell) {
    ++cells;
    all_inside = all_inside && workspace_.Contains(cell);
    return true;
  });
  if (inside) *inside = all_inside;
  return cells;
}

template <int Dim>
double GridTrajectoryProblem<Dim>::Evaluate(std::span<const double> x) const {
  return Cost<true>(x);
}

template <int Dim>
double GridTrajectoryProblem<Dim>::EvaluateWithoutMemo(std::span<const double> x) const {
  return Cost<false>(x);
}

template <int Dim>
template <bool kMemo>
double GridTrajectoryProblem<Dim>::Cost(std::span<const double> x) const {
  // The verdict of one segment (both ends in the grid), through the memo when kMemo; the far
  // end's cell before the memo, since it refuses most segments that end outside for less.
  const auto inside = [this](const Point& u_from, const Point& u_to) {
    if constexpr (!kMemo) {
      return GridSegmentInside(u_from, u_to);
    } else {
      Cell<Dim> last;
      for (int axis = 0; axis < Dim; ++axis) last[axis] = FloorToInt(u_to[axis]);
      if (!workspace_.Contains(last)) return false;
      VerdictMemo<Dim>& memo = ThreadMemo<Dim>();
      const auto ends = VerdictMemo<Dim>::Ends(u_from, u_to);
      auto& slot = memo.slots[VerdictMemo<Dim>::SlotOf(memo_owner_, ends)];
      if ((slot.tag >> 1) == memo_owner_ && slot.ends == ends) return (slot.tag & 1) != 0;
      const bool verdict = WalkInside(u_from, u_to);
      slot.tag = 2 * memo_owner_ + (verdict ? 1 : 0);
      slot.ends = ends;
      return verdict;
    }
  };
  double total = 0.0;
  Point from = start_;
  // Each vertex goes to grid coordinates once, as the far end of one segment and then the near
  // end of the next (SegmentInside converts both ends of every segment: the same values).
  Point u_from, u_to;
  bool from_in_grid = ToGrid(from, u_from);
  for (int i = 1; i <= free_vertices_ + 1; ++i) {
    const Point to = Vertex(x, i);
    const bool to_in_grid = ToGrid(to, u_to);
    const SegmentLengths<Dim> lengths = Lengths<Dim>(from, to);
    // Eq. (3): the Chebyshev step plus epsilon times the Euclidean one.
    total += lengths.chebyshev + weights_.epsilon * lengths.euclidean;
    // Eqs. (6)-(7): p1 |segment| + p2 for each segment whose cells leave the workspace.
    if (!(from_in_grid && to_in_grid && inside(u_from, u_to)))
      total += weights_.p1 * lengths.euclidean + weights_.p2;
    from = to;
    u_from = u_to;
    from_in_grid = to_in_grid;
  }
  return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
}

template <int Dim>
bool GridTrajectoryProblem<Dim>::IsFeasible(std::span<const double> x) const {
  if (static_cast<int>(x.size()) != dimension()) return false;
  Point from = start_;
  for (int i = 1; i <= free_vertices_ + 1; ++i) {
    const Point to = Vertex(x, i);
    if (!SegmentInside(from, to)) return false;
    from = to;
  }
  return true;
}

template <int Dim>
TrajectoryReport GridTrajectoryProblem<Dim>::EvaluateDetailed(std::span<const double> x) const {
  TrajectoryReport report;
  report.vertices.push_back(start_vector_);
  Point from = start_;
  for (int i = 1; i <= free_vertices_ + 1; ++i) {
    const Point to = Vertex(x, i);
    const SegmentLengths<Dim> lengths = Lengths<Dim>(from, to);
    SegmentReport segment;
    segment.chebyshev = lengths.chebyshev;
    segment.euclidean = lengths.euclidean;
    segment.cells = CountSegmentCells(from, to, &segment.inside);
    report.cost += lengths.chebyshev + weights_.epsilon * lengths.euclidean;
    report.chebyshev_sum += lengths.chebyshev;
    if (!segment.inside) {
      report.penalised_cost += weights_.p1 * lengths.euclidean + weights_.p2;
      report.feasible = false;
    }
    report.segments.push_back(segment);
    report.vertices.emplace_back(to.begin(), to.end());
    from = to;
  }
  report.penalised_cost += report.cost;
  return report;
}

namespace {

template <int Dim>
std::array<double, Dim> ToPoint(std::span<const double> q) {
  std::array<double, Dim> point;
  for (int axis = 0; axis < Dim; ++axis) point[axis] = q[static_cast<std::size_t>(axis)];
  return point;
}

}  // namespace

template <int Dim>
bool GridTrajectoryProblem<Dim>::PointValid(std::span<const double> q) const {
  const Point point = ToPoint<Dim>(q);
  return SegmentInside(point, point);
}

template <int Dim>
bool GridTrajectoryProblem<Dim>::SegmentValid(std::span<const double> from,
                                              std::span<const double> to) const {
  return SegmentInside(ToPoint<Dim>(from), ToPoint<Dim>(to));
}

template <int Dim>
double GridTrajectoryProblem<Dim>::SegmentCost(std::span<const double> from,
                                               std::span<const double> to) const {
  const SegmentLengths<Dim> lengths = Lengths<Dim>(ToPoint<Dim>(from), ToPoint<Dim>(to));
  return lengths.chebyshev + weights_.epsilon * lengths.euclidean;  // as Cost sums it, eq. (3)
}

template <int Dim>
double GridTrajectoryProblem<Dim>::SegmentPenalty(std::span<const double> from,
                                                  std::span<const double> to) const {
  const SegmentLengths<Dim> lengths = Lengths<Dim>(ToPoint<Dim>(from), ToPoint<Dim>(to));
  return weights_.p1 * lengths.euclidean + weights_.p2;  // as Cost adds it, eq. (6)
}

template <int Dim>
std::vector<ProblemParameter> GridTrajectoryProblem<Dim>::Describe() const {
  std::vector<ProblemParameter> parameters = {
      {"n", std::to_string(free_vertices_), "-", "free vertices of the polyline"},
      {"start", fmt::format("({})", fmt::join(start_vector_, ", ")), unit_, "fixed first vertex"},
      {"end", fmt::format("({})", fmt::join(end_vector_, ", ")), unit_, "fixed last vertex"},
      {"epsilon", fmt::format("{}", weights_.epsilon), "-", "Euclidean weight, eq. (3)"},
      {"p1", fmt::format("{}", weights_.p1), "-", "penalty per unit length outside, eq. (6)"},
      {"p2", fmt::format("{}", weights_.p2), unit_, "penalty per segment outside, eq. (6)"},
      {"resolution", fmt::format("({})", fmt::join(workspace_.resolution(), ", ")), unit_,
       "cell size Delta_j, eq. (4)"},
      {"cells", fmt::format("{} of {}", workspace_.Count(), workspace_.cell_count()), "-",
       fmt::format("workspace cells, {} KiB bit-packed", workspace_.MemoryBytes() / 1024)},
  };
  return parameters;
}

template <int Dim>
std::vector<NamedGrid> GridTrajectoryProblem<Dim>::Grids() const {
  return {{"workspace", unit_, "the cells the cost tests segments against", &workspace_}};
}

template class GridTrajectoryProblem<2>;
template class GridTrajectoryProblem<3>;

}  // namespace trajbench
