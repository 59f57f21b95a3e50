#include "trajbench/core/evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajbench {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

Evaluator::Evaluator(const Problem& problem, std::int64_t budget, int threads, Observer* observer,
                     const std::atomic<bool>* stop)
    : problem_(problem),
      budget_(std::max<std::int64_t>(budget, 0)),
      limit_(budget_),
      threads_(std::max(threads, 1)),
      observer_(observer),
      stop_(stop),
      best_value_(kInfinity) {}

void Evaluator::LimitTo(std::int64_t evaluations) {
  limit_ = std::min(budget_, used_ + std::max<std::int64_t>(evaluations, 0));
}

// Inlined into both callers: a batch records each of its points, and most are no improvement
// (a count and a comparison).
[[gnu::always_inline]] inline void Evaluator::Record(std::span<const double> x, double value) {
  ++used_;
  if (value < best_value_ || best_point_.empty()) {
    const bool improved = value < best_value_;
    best_value_ = value;
    best_point_.assign(x.begin(), x.end());
    if (improved) {
      trace_.push_back({used_, value});
      if (observer_) observer_->OnImprovement(trace_.back());
    }
  }
}

double Evaluator::Evaluate(std::span<const double> x) {
  CheckStop();
  if (exhausted()) throw BudgetExhausted{};
  double value = problem_.Evaluate(x);
  if (std::isnan(value)) value = kInfinity;
  Record(x, value);
  return value;
}

void Evaluator::EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& population,
                              Eigen::Ref<Eigen::VectorXd> values) {
  CheckStop();
  const Eigen::Index count = population.cols();
  const Eigen::Index fit = std::min<Eigen::Index>(count, remaining());
  if (fit > 0) {
    problem_.EvaluateBatch(population.leftCols(fit), values.head(fit), threads_);
  }
  // Record in column order, after the parallel part, so the best point and the trace do not
  // depend on the thread count.
  for (Eigen::Index i = 0; i < fit; ++i) {
    if (std::isnan(values[i])) values[i] = kInfinity;
    Record(std::span<const double>(population.col(i).data(), population.rows()), values[i]);
  }
  if (fit < count) {
    values.tail(count - fit).setConstant(kInfinity);
    throw BudgetExhausted{};
  }
}

}  // namespace trajbench
