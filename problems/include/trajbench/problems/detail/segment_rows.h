#pragma once

#include <algorithm>
#include <array>

#include "trajbench/problems/cell_grid.h"
#include "trajbench/problems/clearance.h"
#include "trajbench/problems/detail/segment_cells.h"

namespace trajbench {

enum class RowVerdict { kInside, kOutside, kUnknown };  // kUnknown: the walk decides

// Rows are tried on segments whose span box has at most kMostRows + 1 rows; longer ones go to
// the walk, whose jumps skip open space that rows would each load (delta2d's uniform candidates:
// 152 ns an evaluation with 40, 168 ns with 64; docs/performance.md).
inline constexpr int kMostRows = 40;

// Whether B holds one of the cells outside the set among those from `low` to `high` on the major
// axis in row `row`, each tested by the slab test that defines B (SegmentMeetsBox; the cells lie
// in the segment's span box). Not inlined: inlined, its divisions' registers made SegmentRows'
// loop keep its row count and its constants in memory.
[[gnu::noinline]] inline bool RowMeetsOutside(const ClearanceGrid<2>::FreeRuns& runs,
                                              const std::array<double, 2>& from,
                                              const std::array<double, 2>& delta, int major,
                                              int row, int low, int high) {
  for (int outside = runs.FirstOutside(row, low, high); outside <= high;
       outside = runs.FirstOutside(row, outside + 1, high)) {
    Cell<2> cell;
    cell[major] = outside;
    cell[1 - major] = row;
    if (SegmentMeetsBox<2>(from, delta, cell, cell)) return true;
  }
  return false;
}

// The walk's verdict on a 2D segment from its rows along the minor axis m (|delta_m| <=
// |delta_M|): per row a few floating-point operations and one load of a free run
// (ClearanceGrid::FreeRuns), and rows do not wait for one another, where the walk is a chain of
// probe, promise and jump. A segment that runs within a cell or two of a curved edge for dozens
// of cells (delta2d's good candidates) costs the walk a probe every cell or two.
// `lower`..`upper` is the segment's span box (cells ceil(min) - 1 .. floor(max) per axis), which
// holds B and must lie in the grid's box. kUnknown for a still minor axis (one row: the span
// box, known to hold a cell outside), a slope beyond 2^30, and more than kMostRows + 1 rows.
// Not inlined, so that WalkInside's other paths keep their registers (and their inlining).
//
// Why the verdict is the walk's. Every cell c of B comes within 2^-20 on each axis of the exact
// segment x(t) between the computed ends at some t in [0, 1] (the proof above SegmentCover,
// trajectory_problem.cc). For c in row r, x_m(t) lies in [min_m, max_m] (the ends' m) and within
// 2^-20 of [r, r + 1], so within 2^-20 of [clamp(r), clamp(r + 1)] (clamped to [min_m, max_m]),
// and x_M(t) = from_M + (x_m(t) - from_m) * slope within |slope| 2^-20 of the values X at those
// two points. X computed (clamp(y) - from_m is at most delta_m, each of the slope, the
// difference, the product and the sum rounded once, all below 2^31) is within 2^-19 of the exact
// one. With c_M within 2^-20 of [x_M(t) - 1, x_M(t)], c_M lies between floor(low - w) and
// floor(high + w), low and high the computed X at the row's two ends in order, w = |slope| e +
// 2e (e = kSampleMargin = 2^-16: more than those errors and the rounding of the sums, under
// 2^-22). So each row's range holds its cells of B; when no range holds a cell outside, B is
// inside, and a cell outside in a range is in B exactly when the slab test says so.
[[gnu::noinline]] inline RowVerdict SegmentRows(const ClearanceGrid<2>& clearance,
                                                const std::array<double, 2>& from,
                                                const std::array<double, 2>& to,
                                                const Cell<2>& lower, const Cell<2>& upper) {
  constexpr double e = kSampleMargin;
  const std::array<double, 2> delta{to[0] - from[0], to[1] - from[1]};
  const int major = std::abs(delta[0]) >= std::abs(delta[1]) ? 0 : 1, minor = 1 - major;
  if (delta[minor] == 0.0) return RowVerdict::kUnknown;  // one row: its span box holds a cell out
  if (upper[minor] - lower[minor] > kMostRows) return RowVerdict::kUnknown;
  const double slope = delta[major] / delta[minor];
  // A nearly still minor axis (the slope might overflow to infinity, and 0 * inf is NaN).
  if (!(std::abs(slope) <= 0x1.0p30)) return RowVerdict::kUnknown;
  const double min_m = std::min(from[minor], to[minor]), max_m = std::max(from[minor], to[minor]);
  // (above: the band's 2^-20 on m moves x_M by |slope| 2^-20, the computed X is off by 2^-19)
  const double widen = std::abs(slope) * e + 2 * e;
  const auto major_at = [&](double y) {
    return from[major] + (std::clamp(y, min_m, max_m) - from[minor]) * slope;
  };
  const ClearanceGrid<2>::FreeRuns runs = clearance.Runs(major);
  // The rows in order; x_M at each boundary between them, once. The side of the row on which x_M
  // is lowest is fixed by the slope's sign, so each sign gets its own loop, with no choice inside.
  const auto scan = [&]<bool kRising>() {
    double boundary = lower[minor];
    double at_start = major_at(boundary);
    std::size_t line = static_cast<std::size_t>(lower[minor]) * runs.across;
    for (int row = lower[minor]; row <= upper[minor]; ++row, line += runs.across) {
      boundary += 1.0;
      const double at_end = major_at(boundary);
      const double at_low = kRising ? at_start : at_end, at_high = kRising ? at_end : at_start;
      at_start = at_end;
      // Truncation, then the span box: floor wherever the value is >= 0, and a range that only
      // grows (by cell 0) where it is not; integer clamps, which compile to no branch.
      const int cell_low = std::max(static_cast<int>(at_low - widen), lower[major]);
      const int cell_high = std::min(static_cast<int>(at_high + widen), upper[major]);
      // FirstOutside's first load, on the line's offset kept across rows: runs.RangeInside here
      // cost 3-7 % more instructions and F' delta2d 5-7 % more time.
      if (runs.run[line + static_cast<std::size_t>(cell_low) * runs.along] > cell_high - cell_low)
        continue;
      if (RowMeetsOutside(runs, from, delta, major, row, cell_low, cell_high))
        return RowVerdict::kOutside;
    }
    return RowVerdict::kInside;
  };
  return slope > 0.0 ? scan.template operator()<true>() : scan.template operator()<false>();
}

}  // namespace trajbench
