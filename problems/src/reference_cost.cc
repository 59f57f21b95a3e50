#include "trajbench/problems/detail/reference_cost.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajbench::detail {
namespace {

// The cells of one axis that the segment's point at parameter t lies in: every c whose closed
// slab [c, c + 1] holds it. Which side of a boundary the point is on is decided by comparing t
// with that axis' own crossing times, (b - from) / delta, as the definition of B does (the slab
// test: a cell belongs to B when the parameter intervals of its slabs meet within [0, 1]); a
// still axis holds from's cell, and the one below too on a boundary. Rounding the point's
// coordinate from + t delta instead can put it on a boundary that the times say it misses (a
// segment passing a cell corner within ~1e-15 cells), which would add a cell the segment misses.
template <int Dim>
std::array<int, 2> SlabsAt(const std::array<double, Dim>& from, const std::array<double, Dim>& to,
                           int axis, double t) {
  const double delta = to[axis] - from[axis];
  if (delta == 0.0) {
    const double lower = std::floor(from[axis]);
    return {static_cast<int>(lower) - (lower == from[axis] ? 1 : 0), static_cast<int>(lower)};
  }
  // B keeps within the segment's span on each axis (segment_cells.h, the far end's rule): a
  // crossing time that rounds to 1 cannot take a cell beyond the far end's.
  const int span_low = static_cast<int>(std::ceil(std::min(from[axis], to[axis]))) - 1;
  const int span_high = static_cast<int>(std::floor(std::max(from[axis], to[axis])));
  const auto time = [&](double boundary) { return (boundary - from[axis]) / delta; };
  // The coordinate's cell as a guess (it is off by at most one), then every slab near it whose
  // interval between its two boundaries' times holds t.
  const int guess = static_cast<int>(std::floor(from[axis] + t * delta));
  int first = guess + 2, last = guess - 2;
  for (int c = std::max(guess - 2, span_low); c <= std::min(guess + 2, span_high); ++c) {
    const double t_low = time(c), t_high = time(c + 1.0);
    if (std::min(t_low, t_high) <= t && t <= std::max(t_low, t_high)) {
      first = std::min(first, c);
      last = std::max(last, c);
    }
  }
  return {first, last};
}

// Adds every cell around the segment's point at parameter t: on each axis every slab holding it.
template <int Dim>
void InsertAround(const std::array<double, Dim>& from, const std::array<double, Dim>& to, double t,
                  std::set<Cell<Dim>>& cells) {
  std::array<int, Dim> low{}, high{};
  for (int axis = 0; axis < Dim; ++axis) {
    const std::array<int, 2> slabs = SlabsAt<Dim>(from, to, axis, t);
    low[axis] = slabs[0];
    high[axis] = slabs[1];
  }
  Cell<Dim> cell = low;
  while (true) {
    cells.insert(cell);
    int axis = 0;
    while (axis < Dim && ++cell[axis] > high[axis]) {
      cell[axis] = low[axis];
      ++axis;
    }
    if (axis == Dim) return;
  }
}

}  // namespace

template <int Dim>
std::set<Cell<Dim>> CollectSegmentCells(const std::array<double, Dim>& from,
                                        const std::array<double, Dim>& to) {
  std::set<Cell<Dim>> cells;
  InsertAround<Dim>(from, to, 0.0, cells);
  InsertAround<Dim>(from, to, 1.0, cells);
  for (int axis = 0; axis < Dim; ++axis) {
    const double delta = to[axis] - from[axis];
    if (delta == 0.0) continue;
    const double low = std::min(from[axis], to[axis]), high = std::max(from[axis], to[axis]);
    for (double plane = std::ceil(low); plane <= high; plane += 1.0)
      InsertAround<Dim>(from, to, (plane - from[axis]) / delta, cells);
  }
  return cells;
}

template <int Dim>
double ReferencePenalisedCost(const GridTrajectoryProblem<Dim>& problem,
                              std::span<const double> x) {
  const CellGrid<Dim>& grid = problem.workspace();
  const int n = problem.free_vertices();
  const CostWeights& w = problem.weights();
  const auto vertex = [&](int i) {
    std::array<double, Dim> q{};
    for (int axis = 0; axis < Dim; ++axis) {
      q[axis] = i == 0       ? problem.start()[axis]
                : i == n + 1 ? problem.end()[axis]
                             : x[static_cast<std::size_t>((i - 1) * Dim + axis)];
    }
    return q;
  };
  double total = 0.0;
  for (int i = 1; i <= n + 1; ++i) {
    const auto from = vertex(i - 1), to = vertex(i);
    double chebyshev = 0.0, squares = 0.0;
    std::array<double, Dim> u_from{}, u_to{};
    for (int axis = 0; axis < Dim; ++axis) {
      const double d = std::abs(to[axis] - from[axis]);
      chebyshev = std::max(chebyshev, d);
      squares += d * d;
      u_from[axis] = grid.ToGrid(axis, from[axis]);
      u_to[axis] = grid.ToGrid(axis, to[axis]);
    }
    const double euclidean = std::sqrt(squares);
    total += chebyshev + w.epsilon * euclidean;
    bool inside = true;
    for (const auto& cell : CollectSegmentCells<Dim>(u_from, u_to))
      inside = inside && grid.Contains(cell);
    if (!inside) total += w.p1 * euclidean + w.p2;
  }
  return total;
}

template std::set<Cell<2>> CollectSegmentCells<2>(const std::array<double, 2>&,
                                                  const std::array<double, 2>&);
template std::set<Cell<3>> CollectSegmentCells<3>(const std::array<double, 3>&,
                                                  const std::array<double, 3>&);
template double ReferencePenalisedCost<2>(const GridTrajectoryProblem<2>&, std::span<const double>);
template double ReferencePenalisedCost<3>(const GridTrajectoryProblem<3>&, std::span<const double>);

}  // namespace trajbench::detail
