#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "trajbench/core/planning_view.h"
#include "trajbench/core/problem.h"
#include "trajbench/problems/cell_grid.h"
#include "trajbench/problems/clearance.h"

namespace trajbench {

// The weights of eqs. (3) and (6).
struct CostWeights {
  double epsilon = 0.1;  // weight of the Euclidean length next to the Chebyshev one, eq. (3)
  double p1 = 5.0;       // penalty per unit of length of a segment that leaves the workspace
  double p2 = 500.0;     // fixed penalty per segment that leaves the workspace, eq. (6)
};

// One segment of a polyline.
struct SegmentReport {
  double chebyshev = 0.0;  // rho_i = max_j |q_i,j - q_i-1,j| (eqs. (2), (3))
  double euclidean = 0.0;  // sqrt(sum_j (q_i,j - q_i-1,j)^2)
  std::int64_t cells = 0;  // |B_i|, the cells the segment touches (conservatively)
  bool inside = true;      // B_i is a subset of the workspace (eq. (5)); theta_i = 0 in eq. (7)
};

// The full evaluation of a decision vector.
struct TrajectoryReport {
  double penalised_cost = 0.0;  // F' (eq. (6)): what Evaluate returns
  double cost = 0.0;            // F (eq. (3))
  double chebyshev_sum = 0.0;   // sum_i rho_i: the duration of eq. (2) times omega_max
  bool feasible = true;         // every segment inside
  std::vector<std::vector<double>> vertices;  // start, the n free vertices, end
  std::vector<SegmentReport> segments;        // n + 1 of them

  // Eq. (2): t = sum rho_i / omega_max, in s when omega_max is in units per second.
  double Duration(double omega_max) const { return chebyshev_sum / omega_max; }
};

// A grid of any dimension, for exports.
using GridRef = std::variant<const CellGrid<2>*, const CellGrid<3>*>;
struct NamedGrid {
  std::string name;         // "A_theta", "A_P", ...
  std::string unit;         // of the real coordinates: "deg" or "mm"
  std::string description;  // one line
  GridRef grid;
};

// A cell set that only exports build (the cost does not use it), owned by the caller.
struct ExportGrid {
  std::string name;
  std::string unit;
  std::string description;
  std::variant<CellGrid<2>, CellGrid<3>> grid;
};

// A polyline from a fixed start to a fixed end through n free vertices (the decision
// vector, n * m coordinates), costed by eq. (6) against a workspace of cells (eq. (5)).
// The decision vector's box is the overall size of the workspace (Section 2).
class TrajectoryProblem : public Problem {
 public:
  TrajectoryProblem(std::string name, Bounds bounds)
      : Problem(std::move(name), std::move(bounds)) {}

  virtual int space_dimension() const = 0;  // m
  virtual int free_vertices() const = 0;    // n
  virtual const std::vector<double>& start() const = 0;
  virtual const std::vector<double>& end() const = 0;
  virtual const CostWeights& weights() const = 0;
  virtual const std::string& unit() const = 0;  // of the coordinates: "deg" or "mm"
  // The workspace cell sets; the first is the one the cost tests against.
  virtual std::vector<NamedGrid> Grids() const = 0;
  // The cell sets an export writes beside Grids() that are not part of the cost, built on
  // `threads` threads when asked (they may take as long as the workspace): none by default.
  virtual std::vector<ExportGrid> ExportOnlyGrids(int /*threads*/) const { return {}; }

  virtual TrajectoryReport EvaluateDetailed(std::span<const double> x) const = 0;
};

// The cost on a grid of Dim dimensions (m = Dim), and its planning view: the same segment
// test and segment cost that Evaluate sums.
template <int Dim>
class GridTrajectoryProblem : public TrajectoryProblem, public PlanningView {
 public:
  using Point = std::array<double, Dim>;

  // Throws InputError if n < 1 or the bounds do not have n * Dim entries.
  GridTrajectoryProblem(std::string name, CellGrid<Dim> workspace, const Point& start,
                        const Point& end, int free_vertices, const CostWeights& weights,
                        Bounds bounds, std::string unit);

  // F' (eq. (6)); +infinity for a non-finite coordinate. Allocation-free. Each thread
  // remembers recent segment verdicts (exact: a verdict is a pure function of the segment's
  // two ends and the task), which spares the walk for a segment met again, as the GA's
  // children meet most of their parents' segments.
  double Evaluate(std::span<const double> x) const override;
  // The same value, every segment walked: what the benchmark of the walk itself measures.
  double EvaluateWithoutMemo(std::span<const double> x) const;
  // Every segment inside the workspace: condition (5).
  bool IsFeasible(std::span<const double> x) const override;
  TrajectoryReport EvaluateDetailed(std::span<const double> x) const override;
  std::vector<ProblemParameter> Describe() const override;

  int space_dimension() const override { return Dim; }
  int free_vertices() const override { return free_vertices_; }
  const std::vector<double>& start() const override { return start_vector_; }
  const std::vector<double>& end() const override { return end_vector_; }
  const CostWeights& weights() const override { return weights_; }
  const std::string& unit() const override { return unit_; }
  std::vector<NamedGrid> Grids() const override;

  // The planning view (core/planning_view.h).
  const Bounds& space_box() const override { return space_box_; }
  std::span<const double> start_point() const override { return start_vector_; }
  std::span<const double> goal_point() const override { return end_vector_; }
  bool PointValid(std::span<const double> q) const override;
  bool SegmentValid(std::span<const double> from, std::span<const double> to) const override;
  double SegmentCost(std::span<const double> from, std::span<const double> to) const override;
  double SegmentPenalty(std::span<const double> from, std::span<const double> to) const override;

  const CellGrid<Dim>& workspace() const { return workspace_; }
  // Whether the cell set B of the segment (real coordinates) lies in the workspace; stops at
  // the first cell outside. Cells outside the grid are outside the workspace.
  bool SegmentInside(const Point& from, const Point& to) const;
  // |B| and whether B lies in the workspace, walking the whole segment.
  std::int64_t CountSegmentCells(const Point& from, const Point& to, bool* inside) const;

 protected:
  // The decision vector's vertex i (0 = start, n + 1 = end).
  Point Vertex(std::span<const double> x, int i) const;

 private:
  // Real coordinates to grid coordinates (eq. (4)); false when a value is not finite or so
  // far outside that its cell index would not fit an int (such a segment is outside).
  bool ToGrid(const Point& q, Point& u) const;
  // SegmentInside for ends already in grid coordinates (both ToGrid true).
  bool GridSegmentInside(const Point& u_from, const Point& u_to) const;
  // The walk of GridSegmentInside after its test of the far end's cell.
  bool WalkInside(const Point& u_from, const Point& u_to) const;
  template <bool kMemo>
  double Cost(std::span<const double> x) const;

  CellGrid<Dim> workspace_;
  ClearanceGrid<Dim> clearance_;  // of workspace_, for SegmentInside's jumps
  // The clearance ahead per orthant (larger jumps), in 2D only: at 2^Dim bytes per cell it
  // would take 47 MB for the 3D task's grid of 180^3 cells (empty there).
  static constexpr bool kOrthantClearance = Dim == 2;
  OrthantClearance<Dim> orthant_clearance_;
  OutsideBoxes<Dim> outside_boxes_;  // of workspace_, when a few boxes make up its outside
  // 1 / Delta_j where Delta_j is a power of two (then (q + k) * (1 / Delta_j) is exactly
  // (q + k) / Delta_j, both the rounding of the same real number), else 0: divide.
  Point grid_scale_{};
  std::uint64_t memo_owner_;  // this task's mark in the threads' verdict memos, unique, > 0
  Point start_, end_;
  std::vector<double> start_vector_, end_vector_;
  Bounds space_box_;  // the first vertex's part of the box
  int free_vertices_;
  CostWeights weights_;
  std::string unit_;
};

extern template class GridTrajectoryProblem<2>;
extern template class GridTrajectoryProblem<3>;

}  // namespace trajbench
