#include "trajbench/problems/cell_grid.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <deque>

namespace trajbench {

template <int Dim>
CellGrid<Dim>::CellGrid(const Cell<Dim>& size, const Point& offset, const Point& resolution)
    : size_(size), offset_(offset), resolution_(resolution) {
  cell_count_ = 1;
  for (int axis = 0; axis < Dim; ++axis) {
    if (size[axis] < 1 || !(resolution[axis] > 0.0)) std::abort();  // callers validate input
    cell_count_ *= size[axis];
  }
  words_.assign(static_cast<std::size_t>((cell_count_ + 63) / 64), 0);
}

template <int Dim>
CellGrid<Dim> CellGrid<Dim>::Covering(const Point& lower, const Point& upper,
                                      const Point& resolution) {
  Cell<Dim> size{};
  Point offset{};
  for (int axis = 0; axis < Dim; ++axis) {
    // A span that is a whole number of cells up to rounding gets exactly that many.
    const double cells = (upper[axis] - lower[axis]) / resolution[axis];
    size[axis] = static_cast<int>(std::ceil(cells - 1e-9));
    if (size[axis] < 1) size[axis] = 1;
    offset[axis] = -lower[axis];
  }
  return CellGrid(size, offset, resolution);
}

template <int Dim>
Cell<Dim> CellGrid<Dim>::CellOf(const Point& q) const {
  Cell<Dim> cell{};
  for (int axis = 0; axis < Dim; ++axis)
    cell[axis] = static_cast<int>(std::floor(ToGrid(axis, q[axis])));
  return cell;
}

template <int Dim>
typename CellGrid<Dim>::Point CellGrid<Dim>::lower() const {
  Point corner{};
  for (int axis = 0; axis < Dim; ++axis) corner[axis] = FromGrid(axis, 0.0);
  return corner;
}

template <int Dim>
typename CellGrid<Dim>::Point CellGrid<Dim>::upper() const {
  Point corner{};
  for (int axis = 0; axis < Dim; ++axis) corner[axis] = FromGrid(axis, size_[axis]);
  return corner;
}

template <int Dim>
void CellGrid<Dim>::Set(const Cell<Dim>& cell, bool member) {
  const std::int64_t index = LinearIndex(cell);
  const std::uint64_t bit = std::uint64_t{1} << (index & 63);
  auto& word = words_[static_cast<std::size_t>(index >> 6)];
  word = member ? (word | bit) : (word & ~bit);
}

template <int Dim>
Cell<Dim> CellGrid<Dim>::CellAt(std::int64_t index) const {
  Cell<Dim> cell{};
  for (int axis = 0; axis < Dim; ++axis) {
    cell[axis] = static_cast<int>(index % size_[axis]);
    index /= size_[axis];
  }
  return cell;
}

template <int Dim>
std::int64_t CellGrid<Dim>::Count() const {
  std::int64_t count = 0;
  for (std::uint64_t word : words_) count += std::popcount(word);
  return count;
}

template <int Dim>
void CellGrid<Dim>::ForEachMember(const std::function<void(const Cell<Dim>&)>& f) const {
  for (std::size_t w = 0; w < words_.size(); ++w) {
    std::uint64_t word = words_[w];
    while (word) {
      const int bit = std::countr_zero(word);
      word &= word - 1;
      f(CellAt(static_cast<std::int64_t>(w) * 64 + bit));
    }
  }
}

template <int Dim>
void CellGrid<Dim>::Fill(const std::function<bool(const Cell<Dim>&)>& member, int threads) {
  // Each thread owns whole 64-bit words, so no two threads write the same word.
  const std::int64_t word_count = static_cast<std::int64_t>(words_.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64) if (threads > 1)
  for (std::int64_t w = 0; w < word_count; ++w) {
    std::uint64_t word = 0;
    const std::int64_t first = w * 64;
    const std::int64_t last = std::min(first + 64, cell_count_);
    for (std::int64_t index = first; index < last; ++index) {
      if (member(CellAt(index))) word |= std::uint64_t{1} << (index - first);
    }
    words_[static_cast<std::size_t>(w)] = word;
  }
}

template class CellGrid<2>;
template class CellGrid<3>;

template <int Dim>
bool Connected(const CellGrid<Dim>& grid, const Cell<Dim>& from, const Cell<Dim>& to) {
  if (!grid.Contains(from) || !grid.Contains(to)) return false;
  std::vector<bool> seen(static_cast<std::size_t>(grid.cell_count()), false);
  std::deque<Cell<Dim>> queue{from};
  seen[static_cast<std::size_t>(grid.LinearIndex(from))] = true;
  while (!queue.empty()) {
    const Cell<Dim> cell = queue.front();
    queue.pop_front();
    if (cell == to) return true;
    for (int axis = 0; axis < Dim; ++axis) {
      for (int step : {-1, 1}) {
        Cell<Dim> next = cell;
        next[axis] += step;
        if (!grid.Contains(next)) continue;
        const auto index = static_cast<std::size_t>(grid.LinearIndex(next));
        if (seen[index]) continue;
        seen[index] = true;
        queue.push_back(next);
      }
    }
  }
  return false;
}

template bool Connected<2>(const CellGrid<2>&, const Cell<2>&, const Cell<2>&);
template bool Connected<3>(const CellGrid<3>&, const Cell<3>&, const Cell<3>&);

}  // namespace trajbench
