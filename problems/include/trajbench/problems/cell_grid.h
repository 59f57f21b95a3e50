#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace trajbench {

// The integer coordinates of one cell.
template <int Dim>
using Cell = std::array<int, Dim>;

// A set of cells inside a box of size[0] x ... cells, one bit per cell: O(1) membership,
// size/8 bytes. The cells tile a real coordinate space by the paper's eq. (4): the grid
// coordinate of q along axis j is u_j = (q_j + k_j) / Delta_j (k = offset, Delta =
// resolution), and cell i covers u in [i, i + 1]. Cells outside the box are not in the set.
template <int Dim>
class CellGrid {
 public:
  using Point = std::array<double, Dim>;

  CellGrid() = default;
  CellGrid(const Cell<Dim>& size, const Point& offset, const Point& resolution);
  // The cells of `resolution` that cover [lower, upper], the first one starting at lower.
  static CellGrid Covering(const Point& lower, const Point& upper, const Point& resolution);

  const Cell<Dim>& size() const { return size_; }
  const Point& offset() const { return offset_; }
  const Point& resolution() const { return resolution_; }
  std::int64_t cell_count() const { return cell_count_; }

  // Eq. (4): real coordinate -> grid coordinate, and back.
  double ToGrid(int axis, double q) const { return (q + offset_[axis]) / resolution_[axis]; }
  double FromGrid(int axis, double u) const { return u * resolution_[axis] - offset_[axis]; }
  double CellCentre(int axis, int index) const { return FromGrid(axis, index + 0.5); }
  // The cell whose half-open span [i, i + 1) holds q (it may lie outside the box).
  Cell<Dim> CellOf(const Point& q) const;
  // The real-coordinate box of every cell, its lower and upper corners.
  Point lower() const;
  Point upper() const;

  bool InRange(const Cell<Dim>& cell) const {
    for (int axis = 0; axis < Dim; ++axis) {
      // One unsigned comparison checks 0 <= cell < size.
      if (static_cast<unsigned>(cell[axis]) >= static_cast<unsigned>(size_[axis])) return false;
    }
    return true;
  }
  bool Contains(const Cell<Dim>& cell) const {
    if (!InRange(cell)) return false;
    const std::int64_t index = LinearIndex(cell);
    return (words_[static_cast<std::size_t>(index >> 6)] >> (index & 63)) & 1u;
  }
  // Precondition: InRange(cell).
  void Set(const Cell<Dim>& cell, bool member = true);

  // Axis 0 varies fastest.
  std::int64_t LinearIndex(const Cell<Dim>& cell) const {
    std::int64_t index = cell[Dim - 1];
    for (int axis = Dim - 2; axis >= 0; --axis) index = index * size_[axis] + cell[axis];
    return index;
  }
  Cell<Dim> CellAt(std::int64_t index) const;

  // The number of member cells.
  std::int64_t Count() const;
  std::size_t MemoryBytes() const { return words_.size() * sizeof(std::uint64_t); }
  // Calls f(cell) for every member cell in linear-index order.
  void ForEachMember(const std::function<void(const Cell<Dim>&)>& f) const;
  // Sets every cell of the box to member(cell), evaluating cells in parallel on up to `threads`
  // OpenMP threads; the result does not depend on the thread count.
  void Fill(const std::function<bool(const Cell<Dim>&)>& member, int threads);

 private:
  Cell<Dim> size_{};
  Point offset_{};
  Point resolution_{};
  std::int64_t cell_count_ = 0;
  std::vector<std::uint64_t> words_;
};

extern template class CellGrid<2>;
extern template class CellGrid<3>;

// Whether the free cells of `grid` (axis-neighbours only) connect cell `from` to cell `to`.
template <int Dim>
bool Connected(const CellGrid<Dim>& grid, const Cell<Dim>& from, const Cell<Dim>& to);

}  // namespace trajbench
