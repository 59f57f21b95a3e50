#include "trajbench/core/algorithm.h"

#include <gtest/gtest.h>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

class QuadraticProblem : public Problem {
 public:
  QuadraticProblem() : Problem("quadratic", {{-1}, {1}}) {}
  double Evaluate(std::span<const double> x) const override { return x[0] * x[0]; }
};

// Walks from the upper bound to the lower in fixed steps: a deterministic toy algorithm.
class Walker : public IterativeAlgorithm {
 public:
  Walker(std::int64_t iterations, bool fail = false)
      : IterativeAlgorithm(iterations), fail_(fail) {}
  std::string_view name() const override { return "walker"; }

 protected:
  void Initialize(SearchContext& context) override { x_ = context.bounds.upper[0]; }
  bool Step(SearchContext& context, std::int64_t) override {
    if (fail_) throw std::runtime_error("diverged");
    x_ -= 0.25;
    context.evaluator.Evaluate(std::vector<double>{x_});
    return x_ > -1.0;
  }

 private:
  bool fail_;
  double x_ = 0;
};

// The names are the trial records' (trials.jsonl): each value's is pinned here.
TEST(Termination, RoundTripsThroughText) {
  test_support::ExpectNames<Termination>({{Termination::kBudgetExhausted, "budget_exhausted"},
                                          {Termination::kIterationLimit, "iteration_limit"},
                                          {Termination::kConverged, "converged"},
                                          {Termination::kStopped, "stopped"},
                                          {Termination::kFailed, "failed"}},
                                         TerminationFromString);
  EXPECT_THROW(TerminationFromString("bored"), InputError);
}

TEST(Algorithm, RunStopsAtTheBudget) {
  QuadraticProblem problem;
  Walker walker(100);
  Rng rng(1);
  const RunResult result = walker.Run(problem, {.budget = 3}, rng);
  EXPECT_EQ(result.termination, Termination::kBudgetExhausted);
  EXPECT_EQ(result.evaluations, 3);
  EXPECT_DOUBLE_EQ(result.best_value, 0.25 * 0.25);
  EXPECT_EQ(result.best_point, std::vector<double>{0.25});
}

TEST(Algorithm, RunReportsIterationLimitAndConvergence) {
  QuadraticProblem problem;
  Rng rng(1);
  Walker two(2);
  EXPECT_EQ(two.Run(problem, {.budget = 100}, rng).termination, Termination::kIterationLimit);
  Walker many(100);
  const RunResult result = many.Run(problem, {.budget = 100}, rng);
  EXPECT_EQ(result.termination, Termination::kConverged);
  EXPECT_EQ(result.evaluations, 8);
  EXPECT_EQ(result.best_value, 0.0);
  EXPECT_EQ(result.trace.back().evaluations, 4);
}

TEST(Algorithm, RunRecordsAFailureWithItsMessage) {
  QuadraticProblem problem;
  Rng rng(1);
  Walker failing(10, true);
  const RunResult result = failing.Run(problem, {.budget = 100}, rng);
  EXPECT_EQ(result.termination, Termination::kFailed);
  EXPECT_NE(result.message.find("diverged"), std::string::npos);
}

// Not a std::exception: still the trial's failure, not std::terminate.
class ThrowsAnInt : public Algorithm {
 public:
  std::string_view name() const override { return "throws-an-int"; }

 protected:
  Termination Search(SearchContext& context) override {
    context.evaluator.Evaluate(std::vector<double>(context.bounds.dimension(), 0.0));
    throw 42;
  }
};

TEST(Algorithm, RunRecordsAnExceptionOfAnyTypeAsAFailure) {
  QuadraticProblem problem;
  Rng rng(1);
  ThrowsAnInt algorithm;
  const RunResult result = algorithm.Run(problem, {.budget = 100}, rng);
  EXPECT_EQ(result.termination, Termination::kFailed);
  EXPECT_EQ(result.message, "the algorithm threw an exception that is not a std::exception");
  EXPECT_EQ(result.evaluations, 1);  // what it did before is kept
}

TEST(Algorithm, ARunStoppedBeforeItsFirstEvaluationIsStoppedNotFailed) {
  QuadraticProblem problem;
  Rng rng(1);
  ThrowsAnInt algorithm;
  const std::atomic<bool> stop{true};
  const RunResult result = algorithm.Run(problem, {.budget = 100, .stop = &stop}, rng);
  EXPECT_EQ(result.termination, Termination::kStopped);
  EXPECT_EQ(result.evaluations, 0);
}

TEST(Algorithm, RunRefusesABadBudget) {
  QuadraticProblem problem;
  Rng rng(1);
  Walker walker(10);
  EXPECT_THROW(walker.Run(problem, {.budget = 0}, rng), InputError);
  EXPECT_THROW(walker.Run(problem, {.budget = 10, .threads = 0}, rng), InputError);
}

}  // namespace
}  // namespace trajbench
