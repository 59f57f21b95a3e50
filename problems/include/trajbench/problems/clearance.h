#pragma once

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

 private:
  Cell<Dim> size_{};
  // Per cell in CellGrid's linear order: 0 outside the set, else the Chebyshev distance to the
  // nearest cell outside it, clamped to 255.
  std::vector<std::uint8_t> distance_;
};

extern template class ClearanceGrid<2>;
extern template class ClearanceGrid<3>;

}  // namespace trajbench
