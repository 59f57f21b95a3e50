#include "trajbench/core/evaluator.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace trajbench {
namespace {

class LinearProblem : public Problem {
 public:
  LinearProblem() : Problem("linear", {{-10}, {10}}) {}
  double Evaluate(std::span<const double> x) const override {
    return x[0] == 0.5 ? std::numeric_limits<double>::quiet_NaN() : x[0];
  }
};

struct CountingObserver : Observer {
  std::vector<TracePoint> seen;
  void OnImprovement(const TracePoint& point) override { seen.push_back(point); }
};

TEST(Evaluator, TracksBestAndRecordsOnlyImprovements) {
  LinearProblem problem;
  CountingObserver observer;
  Evaluator evaluator(problem, 10, 1, &observer);
  for (double x : {3.0, 5.0, 1.0, 2.0, -4.0}) evaluator.Evaluate(std::vector<double>{x});
  EXPECT_EQ(evaluator.used(), 5);
  EXPECT_EQ(evaluator.best_value(), -4.0);
  EXPECT_EQ(evaluator.best_point(), std::vector<double>{-4.0});
  const std::vector<TracePoint> expected = {{1, 3.0}, {3, 1.0}, {5, -4.0}};
  EXPECT_EQ(evaluator.trace(), expected);
  EXPECT_EQ(observer.seen, expected);
}

TEST(Evaluator, NanCostsCountAsInfinityAndNeverWin) {
  LinearProblem problem;
  Evaluator evaluator(problem, 10);
  EXPECT_EQ(evaluator.Evaluate(std::vector<double>{0.5}), std::numeric_limits<double>::infinity());
  evaluator.Evaluate(std::vector<double>{9.0});
  EXPECT_EQ(evaluator.best_value(), 9.0);
}

TEST(Evaluator, BudgetIsAHardCap) {
  LinearProblem problem;
  Evaluator evaluator(problem, 3);
  for (int i = 0; i < 3; ++i) evaluator.Evaluate(std::vector<double>{1.0 * i});
  EXPECT_TRUE(evaluator.exhausted());
  EXPECT_THROW(evaluator.Evaluate(std::vector<double>{-1.0}), BudgetExhausted);
  EXPECT_EQ(evaluator.used(), 3);
}

TEST(Evaluator, BatchPastTheBudgetEvaluatesWhatFitsThenThrows) {
  LinearProblem problem;
  Evaluator evaluator(problem, 5);
  Eigen::MatrixXd population(1, 8);
  population << 7, 6, 5, 4, 3, -2, -1, -9;
  Eigen::VectorXd values(8);
  EXPECT_THROW(evaluator.EvaluateBatch(population, values), BudgetExhausted);
  EXPECT_EQ(evaluator.used(), 5);
  EXPECT_EQ(evaluator.best_value(), 3.0);  // -2, -1, -9 were never evaluated
  EXPECT_EQ(values[4], 3.0);
  EXPECT_TRUE(std::isinf(values[5]));
}

TEST(Evaluator, StageLimitCapsBelowTheBudget) {
  LinearProblem problem;
  Evaluator evaluator(problem, 10);
  evaluator.Evaluate(std::vector<double>{1.0});
  evaluator.LimitTo(2);
  EXPECT_EQ(evaluator.remaining(), 2);
  evaluator.Evaluate(std::vector<double>{1.0});
  evaluator.Evaluate(std::vector<double>{1.0});
  EXPECT_THROW(evaluator.Evaluate(std::vector<double>{1.0}), BudgetExhausted);
  evaluator.ResetLimit();
  EXPECT_EQ(evaluator.remaining(), 7);
  evaluator.LimitTo(100);  // never above the budget
  EXPECT_EQ(evaluator.remaining(), 7);
}

}  // namespace
}  // namespace trajbench

namespace trajbench {
namespace {

TEST(Evaluator, StopFlagEndsTheRunBeforeTheNextEvaluation) {
  LinearProblem problem;
  std::atomic<bool> stop{false};
  Evaluator evaluator(problem, 10, 1, nullptr, &stop);
  evaluator.Evaluate(std::vector<double>{1.0});
  stop = true;
  EXPECT_THROW(evaluator.Evaluate(std::vector<double>{2.0}), StopRequested);
  Eigen::MatrixXd population(1, 2);
  Eigen::VectorXd values(2);
  EXPECT_THROW(evaluator.EvaluateBatch(population, values), StopRequested);
  EXPECT_EQ(evaluator.used(), 1);
}

// The contract every algorithm is held to, in one wording: a point of the wrong size, with a
// NaN or an infinity, or outside the box is refused before it is evaluated.
TEST(Evaluator, RefusesPointsOutsideTheContractNamingTheEvaluation) {
  LinearProblem problem;
  Evaluator evaluator(problem, 10);
  evaluator.Evaluate(std::vector<double>{1.0});
  const auto message = [&](std::vector<double> x) {
    try {
      evaluator.Evaluate(x);
    } catch (const ContractViolation& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({1.0, 2.0}), "evaluation 2: the point has 2 coordinates, the problem has 1");
  EXPECT_EQ(message({}), "evaluation 2: the point has 0 coordinates, the problem has 1");
  EXPECT_EQ(message({std::nan("")}), "evaluation 2: the point coordinate 0 = nan is not a finite number");
  EXPECT_EQ(message({-std::numeric_limits<double>::infinity()}),
            "evaluation 2: the point coordinate 0 = -inf is not a finite number");
  EXPECT_EQ(message({10.5}), "evaluation 2: the point coordinate 0 = 10.5 is outside the bounds [-10, 10]");
  EXPECT_EQ(message({10.0}), "accepted");  // the bounds belong to the box
  EXPECT_EQ(evaluator.used(), 2);          // nothing refused was counted
  EXPECT_EQ(evaluator.best_value(), 1.0);
}

TEST(Evaluator, ABatchWithABadPointEvaluatesNoneOfIt) {
  LinearProblem problem;
  Evaluator evaluator(problem, 10);
  Eigen::MatrixXd population(1, 3);
  population << 1, 20, -3;
  Eigen::VectorXd values(3);
  try {
    evaluator.EvaluateBatch(population, values);
    FAIL() << "accepted";
  } catch (const ContractViolation& e) {
    EXPECT_STREQ(e.what(),
                 "evaluation 2 (point 1 of a batch): the point coordinate 0 = 20 is outside the "
                 "bounds [-10, 10]");
  }
  EXPECT_EQ(evaluator.used(), 0);
  EXPECT_FALSE(evaluator.has_best());
}

TEST(PointContractBreach, IsNothingForAPointOfTheBox) {
  const Bounds box{{-1, 0}, {1, 2}};
  EXPECT_FALSE(PointContractBreach(std::vector<double>{-1, 2}, box));
  EXPECT_EQ(PointContractBreach(std::vector<double>{0}, box).value_or(""),
            "has 1 coordinate, the problem has 2");
  EXPECT_EQ(PointContractBreach(std::vector<double>{0, -0.5}, box).value_or(""),
            "coordinate 1 = -0.5 is outside the bounds [0, 2]");
}

}  // namespace
}  // namespace trajbench
