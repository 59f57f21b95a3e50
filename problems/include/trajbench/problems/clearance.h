#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "trajbench/problems/cell_grid.h"

namespace trajbench {

// For every cell of a CellGrid's box, how far the set extends around it: Radius(cell) is -1 for
// a cell outside the set (or outside the box), else the largest r <= 254 such that every cell
// within Chebyshev distance r of `cell` (the (2r + 1)^Dim block around it) is in the set, cells
// outside the box counting as outside. The segment walk uses it to step over cells it need not
// test (segment_cells.h). One byte per cell.
//
// It also counts the cells outside the set in a box of cells in O(1) (BoxInside): a table of
// prefix counts (a summed-area table), so that a segment whose bounding box of cells lies
// wholly in the set is accepted without a walk. The counts are kept modulo 2^16 (2 bytes per
// corner point): the count of a box of fewer than 2^16 cells is below 2^16, so it is zero
// exactly when its residue is, and larger boxes are not counted. In 2D it keeps the free runs
// along each axis too (FreeRuns, 4 bytes per cell), for the rows of detail/segment_rows.h.
template <int Dim>
class ClearanceGrid {
 public:
  ClearanceGrid() = default;
  explicit ClearanceGrid(const CellGrid<Dim>& grid);

  int Radius(const Cell<Dim>& cell) const {
    for (int axis = 0; axis < Dim; ++axis) {
      // One unsigned comparison checks 0 <= cell < size.
      if (static_cast<unsigned>(cell[axis]) >= static_cast<unsigned>(size_[axis])) return -1;
    }
    std::size_t index = static_cast<std::size_t>(cell[Dim - 1]);
    for (int axis = Dim - 2; axis >= 0; --axis)
      index = index * static_cast<std::size_t>(size_[axis]) + static_cast<std::size_t>(cell[axis]);
    return int{distance_[index]} - 1;
  }

  // True when every cell c with lower <= c <= upper (per axis) is in the set. False when one
  // is not, and also when the box is empty, reaches outside the grid's box or has 2^16 cells
  // or more (too large to count; callers then test its cells another way). 2^Dim loads of the
  // prefix-count table (inclusion-exclusion).
  bool BoxInside(const Cell<Dim>& lower, const Cell<Dim>& upper) const {
    return BoxOutside(lower, upper) == 0;
  }
  // The number of cells outside the set in that box, or -1 when it is not counted (empty,
  // reaching outside the grid's box, or 2^16 cells or more).
  int BoxOutside(const Cell<Dim>& lower, const Cell<Dim>& upper) const {
    std::int64_t cells = 1;
    for (int axis = 0; axis < Dim; ++axis) {
      if (lower[axis] < 0 || upper[axis] >= size_[axis] || lower[axis] > upper[axis]) return -1;
      cells *= upper[axis] - lower[axis] + 1;
    }
    if (cells >= kLargestCountedBox) return -1;
    // Corner k takes upper + 1 on the axes of k's bits and lower on the others; the count in
    // the box is the sum of the corners' prefix counts with sign (-1)^(Dim - bits of k).
    // Unsigned arithmetic wraps modulo 2^16, the residue of the true count, which is below
    // 2^16: the sum is that count exactly.
    std::uint16_t outside = 0;
    for (unsigned corner = 0; corner < (1u << Dim); ++corner) {
      std::size_t index = 0;
      for (int axis = Dim - 1; axis >= 0; --axis) {
        const int at = (corner >> axis) & 1u ? upper[axis] + 1 : lower[axis];
        index = index * static_cast<std::size_t>(size_[axis] + 1) + static_cast<std::size_t>(at);
      }
      const bool add = ((Dim - std::popcount(corner)) & 1) == 0;
      outside = static_cast<std::uint16_t>(add ? outside + prefix_outside_[index]
                                               : outside - prefix_outside_[index]);
    }
    return outside;
  }

  // In 2D (the tables are empty in 3D), per axis: each cell holds the length of the run of set
  // cells that starts at it and goes up that axis (0 outside, saturating at 65535), so that a
  // range of cells along the axis shorter than a run is tested with one load.
  struct FreeRuns {
    const std::uint16_t* run;
    std::size_t along, across;  // index steps along the axis and along the other one

    // The first index from `low` up to `high` along the axis, in the line whose other
    // coordinate is `line`, whose cell is not in the set; high + 1 when all are (or low > high).
    // Precondition: the cells lie in the box.
    int FirstOutside(int line, int low, int high) const {
      const std::uint16_t* line_start = run + static_cast<std::size_t>(line) * across;
      while (low <= high) {
        const int length = line_start[static_cast<std::size_t>(low) * along];
        if (length == 0) return low;
        low += length;
      }
      return high + 1;
    }
    bool RangeInside(int line, int low, int high) const {
      return FirstOutside(line, low, high) > high;
    }
  };
  FreeRuns Runs(int axis) const requires(Dim == 2) {
    const auto width = static_cast<std::size_t>(size_[0]);
    return {free_run_[axis].data(), axis == 0 ? 1 : width, axis == 0 ? width : 1};
  }

 private:
  Cell<Dim> size_{};
  // Per cell in CellGrid's linear order: 0 outside the set, else the Chebyshev distance to the
  // nearest cell outside it, clamped to 255.
  std::vector<std::uint8_t> distance_;
  static constexpr std::int64_t kLargestCountedBox = std::int64_t{1} << 16;
  // Per corner point p of the grid, (size[0] + 1) x ... points in the same linear order: the
  // number of cells c < p (on every axis) outside the set, modulo 2^16.
  std::vector<std::uint16_t> prefix_outside_;
  // 2D only: per axis, per cell in linear order, the run of set cells starting there (above).
  std::array<std::vector<std::uint16_t>, 2> free_run_;
};

// How far the set extends ahead of each cell, per orthant: Radius(orthant, cell) is -1 for a cell
// outside the set (or the box), else the largest r <= 254 such that every cell c with
// cell[a] <= c[a] <= cell[a] + r on each axis a, mirrored on the axes of `orthant` (bit a set:
// cell[a] - r <= c[a] <= cell[a]), is in the set, cells outside the box counting as outside.
// A walk that moves in that orthant only ever visits cells ahead of the one it stands on, so this
// promise is all it needs (segment_cells.h); it holds wherever ClearanceGrid's does and is often
// much larger: an outside cell behind the walk or on the side it moves away from does not limit
// it (a trajectory running along the workspace's edge or past an obstacle's corner).
// 2^Dim bytes per cell, one table per orthant: a walk reads only its own.
template <int Dim>
class OrthantClearance {
 public:
  OrthantClearance() = default;
  explicit OrthantClearance(const CellGrid<Dim>& grid);
  int Radius(unsigned orthant, const Cell<Dim>& cell) const {
    for (int axis = 0; axis < Dim; ++axis) {
      if (static_cast<unsigned>(cell[axis]) >= static_cast<unsigned>(size_[axis])) return -1;
    }
    std::size_t index = static_cast<std::size_t>(cell[Dim - 1]);
    for (int axis = Dim - 2; axis >= 0; --axis)
      index = index * static_cast<std::size_t>(size_[axis]) + static_cast<std::size_t>(cell[axis]);
    return int{reach_[orthant * cell_count_ + index]} - 1;
  }

 private:
  Cell<Dim> size_{};
  std::size_t cell_count_ = 0;
  // Orthant-major, then CellGrid's linear order: 0 outside the set, else the radius + 1.
  std::vector<std::uint8_t> reach_;
};

// The cells of a CellGrid's box that are outside its set, as a short list of boxes of cells, and
// the boxes that overlap a given box of cells. A segment whose span box lies in the grid's box is
// inside exactly when its cell set B meets none of them (a few divisions decide each), whatever
// its length and however closely it passes their corners: the maze's rectangles. The boxes come
// from a greedy cover (each as long as it can be on axis 0, then as wide on axis 1, ...). A set
// that needs more than kMostBoxes of them (four words of bit mask per query), or whose boxes are
// more than a quarter thin, is not kept, and the walk decides: kept() is false for the delta
// robot's curved workspaces.
template <int Dim>
class OutsideBoxes {
 public:
  static constexpr int kMostBoxes = 256;
  static constexpr int kThinBox = 2;  // cells: a box at most this thick on an axis is thin

  OutsideBoxes() = default;
  explicit OutsideBoxes(const CellGrid<Dim>& grid);

  bool kept() const { return kept_; }
  int box_count() const { return static_cast<int>(boxes_.size()); }

  // Calls test(low, high) with the part low..high of each box that overlaps the box of cells
  // lower..upper (which must lie in the grid's box), until one call returns true; returns
  // whether one did. WalkInside's test is SegmentMeetsBox (segment_cells.h) over the segment's
  // span box: whether B meets a cell outside.
  template <typename Test>
  bool AnyOverlap(const Cell<Dim>& lower, const Cell<Dim>& upper, Test&& test) const {
    // The boxes that overlap lower..upper, word by word (bit k % 64 of word k / 64 for box k):
    // on every axis, a lower end <= upper and an upper end >= lower.
    const auto overlapping = [&](std::size_t word) {
      std::uint64_t candidates = ~std::uint64_t{0};
      for (int axis = 0; axis < Dim; ++axis) {
        const std::size_t row = word * static_cast<std::size_t>(size_[axis]);
        candidates &= lower_at_most_[axis][row + static_cast<std::size_t>(upper[axis])] &
                      upper_at_least_[axis][row + static_cast<std::size_t>(lower[axis])];
      }
      return candidates;
    };
    // Always inlined, with `test`: the maze's hottest loop (as a call, the compiler's choice once
    // WalkInside grew, it cost the instruction gate's eval:maze2d 1.18x).
    const auto any_meets = [&](std::size_t word,
                               std::uint64_t candidates) __attribute__((always_inline)) {
      for (; candidates != 0; candidates &= candidates - 1) {
        const Box& box = boxes_[64 * word + static_cast<std::size_t>(std::countr_zero(candidates))];
        Cell<Dim> low, high;
        for (int axis = 0; axis < Dim; ++axis) {
          low[axis] = std::max(box.lower[axis], lower[axis]);
          high[axis] = std::min(box.upper[axis], upper[axis]);
        }
        if (test(low, high)) return true;
      }
      return false;
    };
    // One word apart: the loop over words cost the paper's maze 6-7 % more instructions.
    if (words_ == 1) return any_meets(0, overlapping(0));
    for (std::size_t word = 0; word < words_; ++word)
      if (any_meets(word, overlapping(word))) return true;
    return false;
  }

 private:
  struct Box {
    Cell<Dim> lower, upper;  // inclusive
  };
  std::vector<Box> boxes_;
  bool kept_ = false;
  std::size_t words_ = 0;  // of a mask: (boxes + 63) / 64
  Cell<Dim> size_{};
  // Per axis, word w and index i (at w * size + i): the boxes whose lower end on that axis is
  // <= i, and those whose upper end is >= i.
  std::array<std::vector<std::uint64_t>, Dim> lower_at_most_, upper_at_least_;
};

extern template class ClearanceGrid<2>;
extern template class ClearanceGrid<3>;
extern template class OrthantClearance<2>;
extern template class OrthantClearance<3>;
extern template class OutsideBoxes<2>;
extern template class OutsideBoxes<3>;

}  // namespace trajbench
