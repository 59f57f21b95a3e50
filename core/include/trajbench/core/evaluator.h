#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trajbench/core/problem.h"

namespace trajbench {

// One point of a convergence trace: after `evaluations` evaluations, the best value was
// `best_value`. Traces hold the improvements only, in order.
struct TracePoint {
  std::int64_t evaluations = 0;
  double best_value = 0.0;
  friend bool operator==(const TracePoint&, const TracePoint&) = default;
};

// Told of every improvement of the best-so-far value during a run (progress displays,
// live plots). The trace itself is always recorded by the Evaluator.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void OnImprovement(const TracePoint& point) = 0;
};

// Thrown by Evaluator when an evaluation is asked for past the budget. Algorithm::Run
// catches it: an algorithm never needs to check the budget to stay within it.
struct BudgetExhausted {};

// Thrown by Evaluator when the run's stop flag is set (Ctrl-C): the run ends as kStopped.
struct StopRequested {};

// Thrown by Evaluator for a point that breaks the contract every algorithm is held to: as many
// coordinates as the problem's dimension, each a finite number within the problem's box.
// Algorithm::Run records it as the trial's failure, with the message.
struct ContractViolation : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What is wrong with `x` as a point of `bounds`' box, or nothing: "has 1 coordinate, the
// problem has 6", "coordinate 2 = nan is not a finite number", "coordinate 0 = 1e+09 is outside
// the bounds [-5.12, 5.12]". The one wording of every check of a point (the evaluator's, the
// external protocol's).
std::optional<std::string> PointContractBreach(std::span<const double> x, const Bounds& bounds);

// Every evaluation of a run goes through here: it enforces the evaluation budget as a hard
// cap and the point contract (PointContractBreach: throws ContractViolation, evaluating
// nothing), keeps the best point so far and the convergence trace, and runs batches in
// parallel. NaN costs count as +infinity, so they never become the best.
class Evaluator {
 public:
  // `stop`, when given, is polled before each evaluation or batch: once it is true the
  // evaluator throws StopRequested.
  Evaluator(const Problem& problem, std::int64_t budget, int threads = 1,
            Observer* observer = nullptr, const std::atomic<bool>* stop = nullptr);

  const Problem& problem() const { return problem_; }
  int threads() const { return threads_; }
  std::int64_t budget() const { return budget_; }
  std::int64_t used() const { return used_; }
  // Evaluations left before the current limit (the budget, or a tighter stage limit).
  std::int64_t remaining() const { return limit_ - used_; }
  bool exhausted() const { return used_ >= limit_; }
  // Whether the run's stop flag is set: code that waits (for an external client) polls it.
  bool stop_requested() const { return stop_ && stop_->load(std::memory_order_relaxed); }

  // Evaluates one point; throws BudgetExhausted when none is left, ContractViolation for a
  // point outside the contract.
  double Evaluate(std::span<const double> x);

  // Evaluates the columns of `population` into `values`. If fewer evaluations are left than
  // columns, evaluates (and records) the first ones that fit, sets the rest to +infinity and
  // throws BudgetExhausted.
  void EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& population,
                     Eigen::Ref<Eigen::VectorXd> values);

  // Counts `evaluations` of work done outside Evaluate against the budget, up to what is left:
  // a sampling-based planner's motion checks, in units of the segment checks one evaluation
  // makes, so that its trace and its evaluation count share the optimisers' axis.
  void Charge(std::int64_t evaluations) {
    if (evaluations > 0) used_ += std::min(evaluations, remaining());
  }

  // Lowers the limit to at most `used() + evaluations` (staged refinement runs each stage on
  // part of the budget); ResetLimit() restores the full budget.
  void LimitTo(std::int64_t evaluations);
  void ResetLimit() { limit_ = budget_; }

  bool has_best() const { return !best_point_.empty(); }
  double best_value() const { return best_value_; }
  const std::vector<double>& best_point() const { return best_point_; }
  const std::vector<TracePoint>& trace() const { return trace_; }

 private:
  void Record(std::span<const double> x, double value);
  // Throws ContractViolation for `x`, a point outside the contract, naming the evaluation (and
  // the batch's column) and what is wrong (PointContractBreach).
  [[noreturn]] void ThrowContractViolation(std::span<const double> x,
                                           std::int64_t column = -1) const;
  void CheckStop() const {
    if (stop_ && stop_->load(std::memory_order_relaxed)) throw StopRequested{};
  }

  const Problem& problem_;
  std::int64_t budget_;
  std::int64_t limit_;
  int threads_;
  Observer* observer_;
  const std::atomic<bool>* stop_;
  std::int64_t used_ = 0;
  double best_value_;
  std::vector<double> best_point_;
  std::vector<TracePoint> trace_;
};

}  // namespace trajbench
