#include "trajbench/problems/trajectory_problem.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

#include "trajbench/core/error.h"
#include "trajbench/problems/segment_cells.h"

namespace trajbench {
namespace {

constexpr double kMaxGridCoordinate = 1 << 30;  // cell indices stay well inside an int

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

}  // namespace

template <int Dim>
GridTrajectoryProblem<Dim>::GridTrajectoryProblem(std::string name, CellGrid<Dim> workspace,
                                                  const Point& start, const Point& end,
                                                  int free_vertices, const CostWeights& weights,
                                                  Bounds bounds, std::string unit)
    : TrajectoryProblem(std::move(name), std::move(bounds)),
      workspace_(std::move(workspace)),
      clearance_(workspace_),
      start_(start),
      end_(end),
      start_vector_(start.begin(), start.end()),
      end_vector_(end.begin(), end.end()),
      free_vertices_(free_vertices),
      weights_(weights),
      unit_(std::move(unit)) {
  if (free_vertices < 1 || dimension() != free_vertices * Dim) {
    throw InputError(fmt::format("{}: {} free vertices of {} coordinates need {} bounds, got {}",
                                 this->name(), free_vertices, Dim, free_vertices * Dim,
                                 dimension()));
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
    u[axis] = workspace_.ToGrid(axis, q[axis]);
    if (!(std::abs(u[axis]) < kMaxGridCoordinate)) return false;  // also false for NaN
  }
  return true;
}

template <int Dim>
bool GridTrajectoryProblem<Dim>::SegmentInside(const Point& from, const Point& to) const {
  Point u_from, u_to;
  if (!ToGrid(from, u_from) || !ToGrid(to, u_to)) return false;
  // The far end's cell first: a cheap refusal of most segments that end outside.
  Cell<Dim> last;
  for (int axis = 0; axis < Dim; ++axis) last[axis] = FloorToInt(u_to[axis]);
  if (!workspace_.Contains(last)) return false;
  // The walk steps over cells that the clearance grid shows to be inside (segment_cells.h):
  // the answer is that of testing every cell of B, with fewer tests.
  return WalkSegment<Dim>(u_from, u_to,
                          [this](const Cell<Dim>& cell) { return clearance_.Radius(cell); });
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
  double total = 0.0;
  Point from = start_;
  for (int i = 1; i <= free_vertices_ + 1; ++i) {
    const Point to = Vertex(x, i);
    const SegmentLengths<Dim> lengths = Lengths<Dim>(from, to);
    // Eq. (3): the Chebyshev step plus epsilon times the Euclidean one.
    total += lengths.chebyshev + weights_.epsilon * lengths.euclidean;
    // Eqs. (6)-(7): p1 |segment| + p2 for each segment whose cells leave the workspace.
    if (!SegmentInside(from, to)) total += weights_.p1 * lengths.euclidean + weights_.p2;
    from = to;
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
