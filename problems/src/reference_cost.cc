#include "trajbench/problems/detail/reference_cost.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajbench::detail {
namespace {

// Adds every cell around point p: on each axis the cell holding p_j, and the one below too
// when p_j lies on a boundary.
template <int Dim>
void InsertAround(const std::array<double, Dim>& p, std::set<Cell<Dim>>& cells) {
  std::array<int, Dim> low{}, count{};
  for (int axis = 0; axis < Dim; ++axis) {
    const double lower = std::floor(p[axis]);
    low[axis] = static_cast<int>(lower) - (lower == p[axis] ? 1 : 0);
    count[axis] = lower == p[axis] ? 2 : 1;
  }
  Cell<Dim> cell = low;
  while (true) {
    cells.insert(cell);
    int axis = 0;
    while (axis < Dim && ++cell[axis] >= low[axis] + count[axis]) {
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
  InsertAround<Dim>(from, cells);
  InsertAround<Dim>(to, cells);
  for (int axis = 0; axis < Dim; ++axis) {
    const double delta = to[axis] - from[axis];
    if (delta == 0.0) continue;
    const double low = std::min(from[axis], to[axis]), high = std::max(from[axis], to[axis]);
    for (double plane = std::ceil(low); plane <= high; plane += 1.0) {
      const double t = (plane - from[axis]) / delta;
      std::array<double, Dim> crossing{};
      for (int j = 0; j < Dim; ++j)
        crossing[j] = j == axis ? plane : from[j] + t * (to[j] - from[j]);
      InsertAround<Dim>(crossing, cells);
    }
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
