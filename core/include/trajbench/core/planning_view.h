#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "trajbench/core/problem.h"

namespace trajbench {

// The planning face of a problem whose decision vector is the n free vertices of a polyline
// between a fixed start and a fixed goal in an m-dimensional box (the trajectory tasks): what a
// sampling-based planner needs, with the very tests and costs the problem's Evaluate uses, so
// that a planner's path is costed exactly as the black-box face costs it. All methods are
// const and thread-safe, like Problem::Evaluate.
class PlanningView {
 public:
  virtual ~PlanningView() = default;

  virtual int space_dimension() const = 0;  // m
  virtual int free_vertices() const = 0;    // n: the decision vector has n * m coordinates
  // The box of one vertex (m coordinates): the problem's box is n copies of it.
  virtual const Bounds& space_box() const = 0;
  virtual std::span<const double> start_point() const = 0;
  virtual std::span<const double> goal_point() const = 0;

  // Whether the cell holding q lies in the workspace (the zero-length segment's test).
  virtual bool PointValid(std::span<const double> q) const = 0;
  // The segment test of the penalised cost: the segment's cells lie in the workspace (eq. (5)).
  virtual bool SegmentValid(std::span<const double> from, std::span<const double> to) const = 0;
  // Eq. (3)'s term of one segment: its Chebyshev length plus epsilon times its Euclidean one.
  virtual double SegmentCost(std::span<const double> from, std::span<const double> to) const = 0;
  // Eq. (6)'s penalty of one segment that leaves the workspace: p1 |segment| + p2.
  virtual double SegmentPenalty(std::span<const double> from,
                                std::span<const double> to) const = 0;
  // An admissible cost-to-go from q to the goal: the straight segment's cost, a lower bound on
  // any path's since eq. (3)'s term is a norm of the step (triangle inequality).
  double CostToGo(std::span<const double> q) const { return SegmentCost(q, goal_point()); }
};

// The problem's planning view, or nullptr when it has none (the test functions).
inline const PlanningView* PlanningViewOf(const Problem& problem) {
  return dynamic_cast<const PlanningView*>(&problem);
}

}  // namespace trajbench

namespace trajbench {

// The path a sampling-based planner found, as found (any number of vertices), beside the
// trial's best point (that path reduced to the task's n free vertices).
struct PlannedPath {
  double cost = 0.0;  // F of the path (eq. (3) summed over its segments); +infinity: none found
  int vertices = 0;   // start and goal included; 0 when none was found
  std::int64_t segment_checks = 0;  // the trial's work: motion checks + (n + 1) per evaluation
  friend bool operator==(const PlannedPath&, const PlannedPath&) = default;
};

}  // namespace trajbench
