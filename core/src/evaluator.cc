#include "trajbench/core/evaluator.h"

#include <fmt/format.h>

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

std::optional<std::string> PointContractBreach(std::span<const double> x, const Bounds& bounds) {
  const std::size_t dimension = bounds.lower.size();
  if (x.size() != dimension) {
    return fmt::format("has {} coordinate{}, the problem has {}", x.size(),
                       x.size() == 1 ? "" : "s", dimension);
  }
  for (std::size_t i = 0; i < dimension; ++i) {
    // One comparison pair per coordinate on the usual path; NaN fails both.
    if (x[i] >= bounds.lower[i] && x[i] <= bounds.upper[i]) [[likely]] continue;
    if (!std::isfinite(x[i])) return fmt::format("coordinate {} = {} is not a finite number", i, x[i]);
    return fmt::format("coordinate {} = {} is outside the bounds [{}, {}]", i, x[i],
                       bounds.lower[i], bounds.upper[i]);
  }
  return std::nullopt;
}

namespace {

// The usual path of every evaluation's check, inlined into both callers: the size, then one
// comparison pair per coordinate with an early exit (a NaN compares false both ways, so it
// counts as outside).
[[gnu::always_inline]] inline bool InContract(const double* x, std::size_t size,
                                              const Bounds& bounds) {
  if (size != bounds.lower.size()) return false;
  const double* lower = bounds.lower.data();
  const double* upper = bounds.upper.data();
  for (std::size_t i = 0; i < size; ++i) {
    if (!(x[i] >= lower[i] && x[i] <= upper[i])) return false;
  }
  return true;
}

}  // namespace

void Evaluator::ThrowContractViolation(std::span<const double> x, std::int64_t column) const {
  const std::string breach = PointContractBreach(x, problem_.bounds()).value();
  throw ContractViolation(
      column < 0
          ? fmt::format("evaluation {}: the point {}", used_ + 1, breach)
          : fmt::format("evaluation {} (point {} of a batch): the point {}", used_ + 1 + column,
                        column, breach));
}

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
  if (!InContract(x.data(), x.size(), problem_.bounds())) [[unlikely]] {
    ThrowContractViolation(x);
  }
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
  // Every point of the part that runs, before any: a batch with a bad point evaluates none.
  const Bounds& bounds = problem_.bounds();
  const auto rows = static_cast<std::size_t>(population.rows());
  for (Eigen::Index i = 0; i < fit; ++i) {
    const double* x = population.col(i).data();
    if (!InContract(x, rows, bounds)) [[unlikely]] {
      ThrowContractViolation(std::span<const double>(x, rows), i);
    }
  }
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
