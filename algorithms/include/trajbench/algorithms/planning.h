#pragma once
// What the sampling-based planners (ompl_planners.h) share with the rest of the algorithms
// target and with the harness, with no OMPL header: the work counted in segment checks, the
// memo of segment verdicts, the reduction of a found path to the task's n free vertices, and
// the as-found path a planner's trial reports.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/planning_view.h"

namespace trajbench {

// A planner trial's work in segment checks, the unit the planners share with the optimisers:
// an evaluation of a task with n free vertices checks n + 1 segments, so a budget of B
// evaluations is B (n + 1) checks.
class SegmentBudget {
 public:
  SegmentBudget(std::int64_t checks_per_evaluation, std::int64_t limit)
      : per_evaluation_(checks_per_evaluation), limit_(limit) {}

  std::int64_t per_evaluation() const { return per_evaluation_; }
  std::int64_t limit() const { return limit_; }
  std::int64_t used() const { return used_; }
  std::int64_t left() const { return limit_ - used_; }
  // Spends `checks` when they fit in what is left (true), else nothing (false).
  bool TrySpend(std::int64_t checks) {
    if (checks > left()) return false;
    used_ += checks;
    return true;
  }

 private:
  std::int64_t per_evaluation_;
  std::int64_t limit_;
  std::int64_t used_ = 0;
};

// A trial's segment verdicts by the two ends' exact coordinates: each segment is checked (one
// unit of the budget) at most once; a segment the planner's own motion check accepted is known.
class SegmentMemo {
 public:
  SegmentMemo(const PlanningView& view, SegmentBudget& budget) : view_(view), budget_(budget) {}

  // The verdict of the segment from `a` to `b`: the memo's, else the view's test when one more
  // check fits in the budget, else nothing (unknown).
  std::optional<bool> Verdict(std::span<const double> a, std::span<const double> b);
  // Checks `reserve` of the budget that Verdict leaves unspent (evaluations still to come).
  void set_reserve(std::int64_t checks) { reserve_ = checks; }
  void Remember(std::span<const double> a, std::span<const double> b, bool valid);

 private:
  using Key = std::pair<std::vector<double>, std::vector<double>>;
  const PlanningView& view_;
  SegmentBudget& budget_;
  std::map<Key, bool> verdicts_;
  std::int64_t reserve_ = 0;
};

// Reduces `path` (start first, goal last, every segment valid) to a decision vector of the
// task's n free vertices: the subsequence of the path's vertices, start and goal kept, with at
// most n + 1 segments that minimises the penalised cost (eq. (6)) of its segments, by dynamic
// programming over the path's vertices (the shortest with every segment valid whenever there
// is one and the budget affords its checks; a segment whose verdict the budget cannot afford
// counts as leaving the workspace). Padded to n free vertices when shorter: the costliest
// valid segment is halved (the midpoint is collinear) while both halves are valid, else the
// vertex is repeated. Returns n * m coordinates.
std::vector<double> ReducePath(const PlanningView& view,
                               const std::vector<std::vector<double>>& path, SegmentMemo& memo);

// F of a path (eq. (3) summed over its segments in order, as the penalised cost sums them).
double PathCost(const PlanningView& view, const std::vector<std::vector<double>>& path);

// An algorithm that plans a path (the sampling-based planners) and reports it as found.
class PathPlanner {
 public:
  virtual ~PathPlanner() = default;
  // The last run's path as found; nothing before a run.
  virtual std::optional<PlannedPath> planned_path() const = 0;
};

// The path `algorithm`'s last run found when it is a planner; nothing for other algorithms.
std::optional<PlannedPath> PlannedPathOf(const Algorithm& algorithm);

}  // namespace trajbench
