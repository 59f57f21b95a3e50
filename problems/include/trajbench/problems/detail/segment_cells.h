#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "trajbench/problems/cell_grid.h"

namespace trajbench {

// floor(x) for |x| < 2^31, as an int: the same value as std::floor, which without SSE4.1 is
// a call into libm. Truncation rounds toward zero, so a negative non-integer is one too high.
inline int FloorToInt(double x) {
  const int truncated = static_cast<int>(x);
  return truncated - (static_cast<double>(truncated) > x);
}

// The cell set B of one segment (the paper's first stage, its modified Bresenham algorithm):
// calls visit(cell) once for every closed cell [i, i + 1] x ... that the closed segment from
// `from` to `to` intersects, the endpoints real-valued grid coordinates (eq. (4)). A cell that
// the segment only touches, at a face, an edge or a corner, is included: the set is
// conservative. Cells come in order along the segment; `visit` returns false to stop early
// (at the first cell outside the workspace), and then TraverseSegment returns false.
//
// A voxel walk after Amanatides and Woo ("A Fast Voxel Traversal Algorithm", 1987): between two
// boundary crossings the segment stays in one cell, so the cells are those at t = 0 and those
// on either side of each crossing. Where several axes cross at the same t (through an edge or
// a corner), every cell around that point is visited; an endpoint on a boundary adds the cell
// behind it, and an axis that does not move and lies on a boundary doubles every cell into
// both layers. Crossing times are computed as (boundary - from) / delta for every boundary,
// not accumulated, so exact ties are recognised as ties, the same floating-point values the
// slab test of a cell gives: the walk returns exactly the cells that a brute-force
// segment-box test over the bounding box returns (tests/problems/segment_cells_test.cc).
//
// Precondition: finite coordinates of magnitude below 2^30 (cell indices fit an int).
// Cost: O(number of cells), one division per cell, no allocation.
template <int Dim, typename Visit>
bool TraverseSegment(const std::array<double, Dim>& from, const std::array<double, Dim>& to,
                     Visit&& visit);

// The same walk, able to step over cells known to be accepted: probe(cell) returns -1 to refuse
// the cell (the walk stops and returns false), or r >= 0 to accept it and promise that every
// cell ahead of it within r would be accepted too: every cell whose index is cell's + k * step
// with 0 <= k <= r on each moving axis, and within r of cell's on a still axis (a promise about
// the Chebyshev ball of radius r makes it; OrthantClearance makes this one, which is often
// larger). After a promise of r >= 1 about the walk's current cell, the walk jumps to the state
// it would reach by itself after every event (boundary crossing) before T, the time of the r-th
// next crossing of the soonest axis. Before T no axis crosses more than r boundaries, and each
// crossing moves forward, so every cell those events would visit (the current cell, a cell
// behind it on an axis just crossed, never behind the cell promised about, or beside it on a
// still axis that lies on a boundary) is among the cells promised: skipping them changes
// nothing but the work. The state after the jump is the one the walk computes itself,
// crossing times from the same expression, so the walk goes on exactly as it would have:
// WalkSegment returns what TraverseSegment with visit = (probe(cell) >= 0) returns.
// Cost: as TraverseSegment, but about 3 divisions per axis for a jump over up to r crossings
// per axis; when T is past the far end, the walk ends there.
template <int Dim, typename Probe>
bool WalkSegment(const std::array<double, Dim>& from, const std::array<double, Dim>& to,
                 Probe&& probe) {
  static_assert(Dim >= 1 && Dim <= 3);
  constexpr double kNever = std::numeric_limits<double>::infinity();
  Cell<Dim> cell{};
  int step[Dim];              // +1, -1, or 0 for an axis that does not move
  double delta[Dim];          // to - from
  double boundary[Dim];       // the next cell boundary ahead on a moving axis
  double t_cross[Dim];        // the segment parameter in [0, 1] at which it reaches that boundary
  double t_next[Dim];         // and the boundary after it: computed a crossing ahead, so the
                              // division is off the loop's critical path
  unsigned start_pairs = 0;   // moving axes starting on a boundary: the cell behind touches at 0
  unsigned static_pairs = 0;  // still axes on a boundary: both layers touch all along
  for (int axis = 0; axis < Dim; ++axis) {
    const double lower = FloorToInt(from[axis]);
    const bool on_boundary = lower == from[axis];
    cell[axis] = static_cast<int>(lower);
    delta[axis] = to[axis] - from[axis];
    if (delta[axis] > 0.0) {
      step[axis] = 1;
      boundary[axis] = lower + 1.0;
      if (on_boundary) start_pairs |= 1u << axis;
    } else if (delta[axis] < 0.0) {
      step[axis] = -1;
      if (on_boundary) {
        cell[axis] -= 1;  // moving down from a boundary: the current cell is the lower one
        boundary[axis] = lower - 1.0;
        start_pairs |= 1u << axis;
      } else {
        boundary[axis] = lower;
      }
    } else {
      step[axis] = 0;
      boundary[axis] = 0.0;
      t_cross[axis] = kNever;
      t_next[axis] = kNever;
      if (on_boundary) static_pairs |= 1u << axis;
      continue;
    }
    t_cross[axis] = (boundary[axis] - from[axis]) / delta[axis];
    t_next[axis] = (boundary[axis] + step[axis] - from[axis]) / delta[axis];
  }

  // The crossing time of boundary + k * step on a moving axis: the expression the walk itself
  // uses after k more crossings (boundary values are small integers, so the sum is exact).
  const auto crossing_time = [&](int axis, int k) {
    return (boundary[axis] + static_cast<double>(k * step[axis]) - from[axis]) / delta[axis];
  };

  // Visits every cell that takes, on each axis of `pairs`, the current index or the other one
  // (the one behind on a moving axis, the one below on a still axis), except those that take
  // the other index on every axis of `crossing`: those were visited at the previous event.
  // Returns the probe's answer for the last cell, the current one (subset 0), or -1.
  const auto visit_around = [&](unsigned pairs, unsigned crossing) {
    for (unsigned subset = pairs;; subset = (subset - 1) & pairs) {
      if (crossing == 0 || (subset & crossing) != crossing) {
        Cell<Dim> around = cell;
        for (int axis = 0; axis < Dim; ++axis) {
          if ((subset >> axis) & 1u) around[axis] += step[axis] != 0 ? -step[axis] : -1;
        }
        const int radius = probe(around);
        if (radius < 0 || subset == 0) return radius;
      }
    }
  };

  // The jump described above, with r = radius: false when T is past the far end (then every
  // remaining cell lies within the promise and the walk is done).
  const auto jump = [&](int radius) {
    const int most = radius;  // crossings allowed per axis
    double t_end = kNever;    // T
    int soonest = -1;         // the axis whose crossing it is
    for (int axis = 0; axis < Dim; ++axis) {
      if (step[axis] == 0) continue;
      const double t = crossing_time(axis, most);
      if (t < t_end) t_end = t, soonest = axis;
    }
    if (!(t_end <= 1.0)) return false;
    for (int axis = 0; axis < Dim; ++axis) {
      if (step[axis] == 0) continue;
      if (axis == soonest) {
        // Exactly `most` crossings before T, the next one at T: crossing times strictly grow
        // (boundaries 1 apart, coordinates below 2^30, so no two round to the same t <= 1).
        cell[axis] += most * step[axis];
        boundary[axis] += most * step[axis];
        t_cross[axis] = t_end;
        t_next[axis] = crossing_time(axis, 1);
        continue;
      }
      // k = the number of this axis' crossings before T: crossing_time(k - 1) < T <=
      // crossing_time(k), k in [0, most] (crossing times grow with k). A guess from the
      // straight line, then corrected by the exact times, so only the work depends on it.
      const double ahead = (from[axis] + t_end * delta[axis] - boundary[axis]) * step[axis];
      int k = std::clamp(static_cast<int>(ahead) + 1, 0, most);  // (truncation: a guess)
      double t_k = crossing_time(axis, k);
      while (k < most && t_k < t_end) t_k = crossing_time(axis, ++k);
      while (k > 0) {
        const double before = crossing_time(axis, k - 1);
        if (before < t_end) break;
        --k;
        t_k = before;
      }
      cell[axis] += k * step[axis];
      boundary[axis] += k * step[axis];
      t_cross[axis] = t_k;
      t_next[axis] = crossing_time(axis, 1);
    }
    return true;
  };

  // Shorter jumps cost more divisions than the crossings they skip.
  constexpr int kLeastJump = 3;
  int radius = visit_around(start_pairs | static_pairs, 0);
  if (radius < 0) return false;
  while (true) {
    if (radius >= kLeastJump && !jump(radius)) return true;
    double t = kNever;
    for (int axis = 0; axis < Dim; ++axis) t = std::min(t, t_cross[axis]);
    if (!(t < 1.0)) {
      if (t != 1.0) return true;  // past the far end
      // The far end's rule: B keeps within the segment's span on each axis. The time of the
      // boundary just past the far end can round to exactly 1 when the far end lies an ulp or
      // so short of it, and crossing it would take a cell the segment does not reach (its ends
      // are exact). So at t = 1 a boundary past the far end is not crossed. (An event at
      // exactly t = 1 is the last; the test costs nothing before it.)
      for (int axis = 0; axis < Dim; ++axis)
        if (t_cross[axis] == 1.0 && (boundary[axis] - to[axis]) * step[axis] > 0.0)
          t_cross[axis] = kNever;
      t = kNever;
      for (int axis = 0; axis < Dim; ++axis) t = std::min(t, t_cross[axis]);
      if (t != 1.0) return true;
    }
    unsigned crossing = 0;
    for (int axis = 0; axis < Dim; ++axis) {
      if (t_cross[axis] != t) continue;
      crossing |= 1u << axis;
      cell[axis] += step[axis];
      boundary[axis] += step[axis];
      t_cross[axis] = t_next[axis];  // (boundary[axis] - from[axis]) / delta[axis]
      t_next[axis] = crossing_time(axis, 1);
    }
    if (static_pairs == 0 && (crossing & (crossing - 1)) == 0) {
      radius = probe(cell);  // the common case: one face crossed, one new cell
    } else {
      radius = visit_around(crossing | static_pairs, crossing);
    }
    if (radius < 0) return false;
  }
}

// A cell of B found without the walk: the cell holding the point at parameter t of the segment
// (0 < t < 1), when that point, as computed, lies at least kSampleMargin inside its cell on
// every axis; false when it is that close to a boundary (no cell is claimed then).
//
// Why it is a cell the walk visits: on each moving axis the walk's current cell at parameter t
// is the one reached after the boundary crossings whose computed times (boundary - from) /
// delta are <= t (every crossing at or before t is processed, and after each event the current
// cell is probed). The computed point p = from + t * delta is within 2^-53 (|p| + |delta|) of
// the exact point x(t), and a computed crossing time within a relative 2^-52 of the exact one,
// so with coordinates below 2^30 a point p at least 11 * 2^-23 < kSampleMargin inside its cell
// has x(t) in the same cell, every boundary before it crossed at a computed time <= t and the
// next one at a computed time > t. A still axis keeps p = from, its cell floor(from) (the walk
// visits it, and the cell below too when from lies on a boundary, which the margin excludes).
// So the cell is one that WalkSegment and TraverseSegment visit: an outside cell there proves
// the walk's verdict false.
inline constexpr double kSampleMargin = 1.0 / 65536;  // 2^-16 of a cell

// The cell holding the point p, computed as from + t * (to - from) (each axis rounded on its
// own, as above), when p lies at least kSampleMargin inside it on every axis.
template <int Dim>
bool CellHoldingSample(const std::array<double, Dim>& p, Cell<Dim>& cell) {
  for (int axis = 0; axis < Dim; ++axis) {
    cell[axis] = FloorToInt(p[axis]);
    const double lower = cell[axis];  // f + margin and f + 1 - margin are exact below 2^30
    if (!(p[axis] >= lower + kSampleMargin && p[axis] <= lower + (1.0 - kSampleMargin)))
      return false;
  }
  return true;
}

template <int Dim>
bool CellAtParameter(const std::array<double, Dim>& from, const std::array<double, Dim>& to,
                     double t, Cell<Dim>& cell) {
  std::array<double, Dim> p;
  for (int axis = 0; axis < Dim; ++axis) p[axis] = from[axis] + t * (to[axis] - from[axis]);
  return CellHoldingSample<Dim>(p, cell);
}

// Whether B meets the box of cells lower..upper (per axis) that lies within the segment's span
// box (the cells c with ceil(min) - 1 <= c <= floor(max) per axis, min and max over the ends),
// with delta = to - from: the slab test that defines B (the walk returns exactly the cells whose
// slabs' parameter intervals meet within [0, 1], tests/problems/segment_cells_test.cc), applied
// to the box at once. On a moving axis a cell's interval runs between the crossing times of its
// two boundaries, computed as the walk computes them, (b - from) / delta; those times grow with
// b, so the intervals of the box's cells join into one, between the times of the box's outer
// boundaries, and a cell of the box is in B exactly when these joint intervals meet within
// [0, 1]. A still axis needs no test: every cell of the span box on it holds `from`.
// Always inlined: the maze's box test (OutsideBoxes::AnyOverlap) calls it in its hottest loop,
// where a call, the compiler's choice once SegmentRows calls it too, cost the instruction gate's
// eval:maze2d 1.23x.
template <int Dim>
[[gnu::always_inline]] inline bool SegmentMeetsBox(const std::array<double, Dim>& from,
                                                   const std::array<double, Dim>& delta,
                                                   const Cell<Dim>& lower, const Cell<Dim>& upper) {
  double enter = 0.0, exit = 1.0;
  for (int axis = 0; axis < Dim; ++axis) {
    if (delta[axis] == 0.0) continue;
    double t_low = (lower[axis] - from[axis]) / delta[axis];
    double t_high = (upper[axis] + 1.0 - from[axis]) / delta[axis];
    if (delta[axis] < 0.0) std::swap(t_low, t_high);
    enter = std::max(enter, t_low);
    exit = std::min(exit, t_high);
  }
  return enter <= exit;
}

template <int Dim, typename Visit>
bool TraverseSegment(const std::array<double, Dim>& from, const std::array<double, Dim>& to,
                     Visit&& visit) {
  // Promises nothing (0), so the walk never jumps and visits every cell.
  return WalkSegment<Dim>(from, to, [&](const Cell<Dim>& cell) { return visit(cell) ? 0 : -1; });
}

}  // namespace trajbench
