#include "trajbench/problems/clearance.h"

#include <algorithm>
#include <array>

namespace trajbench {
namespace {

// The next cell of the box in linear order (axis 0 fastest), or the previous one.
template <int Dim>
void Advance(Cell<Dim>& cell, const Cell<Dim>& size, int direction) {
  for (int axis = 0; axis < Dim; ++axis) {
    cell[axis] += direction;
    if (cell[axis] >= 0 && cell[axis] < size[axis]) return;
    cell[axis] = direction > 0 ? 0 : size[axis] - 1;
  }
}

// Calls f(cell) for the cells of the box lower..upper in linear order until it returns false;
// returns whether every call returned true.
template <int Dim, typename F>
bool EveryCell(const Cell<Dim>& lower, const Cell<Dim>& upper, F&& f) {
  for (Cell<Dim> cell = lower;;) {
    if (!f(cell)) return false;
    int axis = 0;
    for (; axis < Dim; ++axis) {
      if (++cell[axis] <= upper[axis]) break;
      cell[axis] = lower[axis];
    }
    if (axis == Dim) return true;
  }
}

}  // namespace

template <int Dim>
ClearanceGrid<Dim>::ClearanceGrid(const CellGrid<Dim>& grid) : size_(grid.size()) {
  const std::int64_t count = grid.cell_count();
  distance_.resize(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) distance_[i] = grid.Contains(grid.CellAt(i)) ? 255 : 0;

  // The 3^Dim - 1 neighbour offsets with their linear-index offsets, split by whether the
  // neighbour comes before the cell in linear order (the forward pass reads those) or after.
  struct Neighbour {
    Cell<Dim> offset;
    std::int64_t linear;
  };
  std::vector<Neighbour> before, after;
  Cell<Dim> offset;
  offset.fill(-1);
  while (true) {
    std::int64_t linear = 0;
    int sign = 0;  // of the offset in linear order: that of its last nonzero component
    for (int axis = Dim - 1; axis >= 0; --axis) {
      linear = linear * size_[axis] + offset[axis];
      if (sign == 0) sign = offset[axis];
    }
    if (sign < 0) before.push_back({offset, linear});
    if (sign > 0) after.push_back({offset, linear});
    int axis = 0;
    while (axis < Dim && ++offset[axis] > 1) offset[axis++] = -1;
    if (axis == Dim) break;
  }

  // distance(c) = min over neighbours n of distance(n) + 1, a neighbour outside the box
  // counting as 0, relaxed in forward and backward raster passes until nothing changes. The
  // fixed point is the shortest-path distance in the 3^Dim-neighbour graph to a cell outside
  // the set, which is the Chebyshev distance (the box is convex, so a shortest path to a cell
  // inside it stays inside it). Two passes usually suffice; the last one only confirms.
  const auto relax = [&](std::int64_t i, const Cell<Dim>& cell,
                         const std::vector<Neighbour>& neighbours) {
    if (distance_[i] == 0) return false;
    int best = distance_[i];
    for (const Neighbour& n : neighbours) {
      bool in_box = true;
      for (int axis = 0; axis < Dim; ++axis) {
        const int index = cell[axis] + n.offset[axis];
        in_box = in_box && index >= 0 && index < size_[axis];
      }
      best = std::min(best, (in_box ? int{distance_[i + n.linear]} : 0) + 1);
    }
    if (best == distance_[i]) return false;
    distance_[i] = static_cast<std::uint8_t>(best);
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    Cell<Dim> cell{};
    for (std::int64_t i = 0; i < count; ++i, Advance<Dim>(cell, size_, 1)) {
      changed |= relax(i, cell, before);
    }
    for (int axis = 0; axis < Dim; ++axis) cell[axis] = size_[axis] - 1;
    for (std::int64_t i = count - 1; i >= 0; --i, Advance<Dim>(cell, size_, -1)) {
      changed |= relax(i, cell, after);
    }
  }

  // The prefix counts: the number of outside cells below each corner point, summed one axis
  // at a time (after the pass over axis a, entry p holds the count over c_a < p_a with the
  // other axes exact), modulo 2^16 (unsigned sums wrap). Points with a zero coordinate stay 0.
  Cell<Dim> points;
  std::int64_t point_count = 1;
  for (int axis = 0; axis < Dim; ++axis) {
    points[axis] = size_[axis] + 1;
    point_count *= points[axis];
  }
  prefix_outside_.assign(static_cast<std::size_t>(point_count), 0);
  for (std::int64_t i = 0; i < count; ++i) {
    if (distance_[i] != 0) continue;
    const Cell<Dim> cell = grid.CellAt(i);
    std::size_t index = 0;
    for (int axis = Dim - 1; axis >= 0; --axis)
      index =
          index * static_cast<std::size_t>(points[axis]) + static_cast<std::size_t>(cell[axis] + 1);
    prefix_outside_[index] = 1;
  }
  std::int64_t stride = 1;  // of axis `axis` in the points' linear order
  for (int axis = 0; axis < Dim; ++axis) {
    const std::int64_t layer = stride * points[axis];
    for (std::int64_t outer = 0; outer < point_count; outer += layer) {
      for (std::int64_t p = outer + stride; p < outer + layer; ++p) {
        const auto at = static_cast<std::size_t>(p);
        prefix_outside_[at] = static_cast<std::uint16_t>(
            prefix_outside_[at] + prefix_outside_[at - static_cast<std::size_t>(stride)]);
      }
    }
    stride = layer;
  }

  // The free runs (2D): along each axis, from the grid's far edge back, a set cell's run is
  // one more than that of the next cell along the axis (0 past the edge), saturating.
  if constexpr (Dim == 2) {
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<std::uint16_t>& run = free_run_[axis];
      run.assign(static_cast<std::size_t>(count), 0);
      const int other = 1 - axis;
      for (int line = 0; line < size_[other]; ++line) {
        int length = 0;
        for (int along = size_[axis] - 1; along >= 0; --along) {
          Cell<2> cell;
          cell[axis] = along;
          cell[other] = line;
          const auto index = static_cast<std::size_t>(grid.LinearIndex(cell));
          length = distance_[index] == 0 ? 0 : std::min(length + 1, 65535);
          run[index] = static_cast<std::uint16_t>(length);
        }
      }
    }
  }
}

template <int Dim>
OrthantClearance<Dim>::OrthantClearance(const CellGrid<Dim>& grid)
    : size_(grid.size()), cell_count_(static_cast<std::size_t>(grid.cell_count())) {
  constexpr unsigned kOrthants = 1u << Dim;
  reach_.assign(kOrthants * cell_count_, 0);
  std::array<std::int64_t, Dim> stride;  // of each axis in the linear order
  stride[0] = 1;
  for (int axis = 1; axis < Dim; ++axis) stride[axis] = stride[axis - 1] * size_[axis - 1];
  for (unsigned orthant = 0; orthant < kOrthants; ++orthant) {
    std::uint8_t* reach = reach_.data() + orthant * cell_count_;
    // The largest block ahead of c is one cell more than the smallest of those ahead of its
    // 2^Dim - 1 neighbours ahead (c + the orthant's direction on a nonempty subset of axes):
    // those blocks and c make up c's. So cells are visited with their neighbours ahead first,
    // in linear order with the axes ahead reversed.
    std::array<int, Dim> ahead;                 // the orthant's direction per axis
    std::array<std::int64_t, kOrthants> shift;  // the linear offset of the neighbour of a subset
    for (int axis = 0; axis < Dim; ++axis) ahead[axis] = (orthant >> axis) & 1u ? -1 : 1;
    for (unsigned subset = 0; subset < kOrthants; ++subset) {
      shift[subset] = 0;
      for (int axis = 0; axis < Dim; ++axis)
        if ((subset >> axis) & 1u) shift[subset] += ahead[axis] * stride[axis];
    }
    Cell<Dim> ordered{};
    for (std::size_t i = 0; i < cell_count_; ++i, Advance<Dim>(ordered, size_, 1)) {
      Cell<Dim> cell;
      std::int64_t linear = 0;
      unsigned edge = 0;  // the axes on which the neighbour ahead lies outside the box
      for (int axis = 0; axis < Dim; ++axis) {
        cell[axis] = ahead[axis] < 0 ? ordered[axis] : size_[axis] - 1 - ordered[axis];
        linear += cell[axis] * stride[axis];
        if (ordered[axis] == 0) edge |= 1u << axis;
      }
      if (!grid.Contains(cell)) continue;  // 0
      // c's radius is one more than the least of its neighbours' radii, which is the least of
      // their stored values (radius + 1); a neighbour outside the box counts as outside, 0.
      int radius = 254;  // the cap (stored + 1 in a byte)
      for (unsigned subset = 1; subset < kOrthants; ++subset)
        radius = std::min(radius, (subset & edge) != 0 ? 0 : int{reach[linear + shift[subset]]});
      reach[linear] = static_cast<std::uint8_t>(radius + 1);
    }
  }
}

template <int Dim>
OutsideBoxes<Dim>::OutsideBoxes(const CellGrid<Dim>& grid) {
  const Cell<Dim>& size = grid.size();
  const auto outside = [&grid](const Cell<Dim>& cell) { return !grid.Contains(cell); };
  std::vector<bool> covered(static_cast<std::size_t>(grid.cell_count()), false);
  Cell<Dim> cell{};
  for (std::int64_t i = 0; i < grid.cell_count(); ++i, Advance<Dim>(cell, size, 1)) {
    if (covered[static_cast<std::size_t>(i)] || grid.Contains(cell)) continue;
    // A new box from its first cell in linear order, grown one layer at a time on each axis in
    // turn while the new layer is outside (cells already covered may be covered again).
    Box box{cell, cell};
    for (int axis = 0; axis < Dim; ++axis) {
      while (box.upper[axis] + 1 < size[axis]) {
        Cell<Dim> layer_lower = box.lower, layer_upper = box.upper;
        layer_lower[axis] = layer_upper[axis] = box.upper[axis] + 1;
        if (!EveryCell<Dim>(layer_lower, layer_upper, outside)) break;
        ++box.upper[axis];
      }
    }
    if (static_cast<int>(boxes_.size()) == kMostBoxes) {
      boxes_.clear();
      return;  // not kept
    }
    boxes_.push_back(box);
    EveryCell<Dim>(box.lower, box.upper, [&](const Cell<Dim>& c) {
      covered[static_cast<std::size_t>(grid.LinearIndex(c))] = true;
      return true;
    });
  }
  // A curved edge takes many thin boxes, which a segment along it overlaps by the dozen: the
  // walk is quicker there (delta2d: 185 of its 274 boxes are at most 2 cells thick; a maze's
  // rectangles, under a tenth).
  const auto thin = std::count_if(boxes_.begin(), boxes_.end(), [](const Box& box) {
    for (int axis = 0; axis < Dim; ++axis)
      if (box.upper[axis] - box.lower[axis] < kThinBox) return true;
    return false;
  });
  if (thin * 4 > static_cast<std::ptrdiff_t>(boxes_.size())) {
    boxes_.clear();
    return;  // not kept
  }
  kept_ = true;
  words_ = (boxes_.size() + 63) / 64;
  size_ = size;
  for (int axis = 0; axis < Dim; ++axis) {
    const auto count = static_cast<std::size_t>(size[axis]);
    lower_at_most_[axis].assign(count * words_, 0);
    upper_at_least_[axis].assign(count * words_, 0);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t k = 0; k < boxes_.size(); ++k) {
        const std::uint64_t bit = std::uint64_t{1} << (k % 64);
        const std::size_t at = k / 64 * count + i;
        const int index = static_cast<int>(i);
        if (boxes_[k].lower[axis] <= index) lower_at_most_[axis][at] |= bit;
        if (boxes_[k].upper[axis] >= index) upper_at_least_[axis][at] |= bit;
      }
    }
  }
}

template class ClearanceGrid<2>;
template class ClearanceGrid<3>;
template class OrthantClearance<2>;
template class OrthantClearance<3>;
template class OutsideBoxes<2>;
template class OutsideBoxes<3>;

}  // namespace trajbench
