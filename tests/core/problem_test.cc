#include "trajbench/core/problem.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

class SumProblem : public Problem {
 public:
  SumProblem() : Problem("sum", {{-1, -1, -1}, {1, 1, 1}}) {}
  double Evaluate(std::span<const double> x) const override { return x[0] + 10 * x[1] + 100 * x[2]; }
};

TEST(Bounds, ContainsAndValidates) {
  Bounds box{{0, 0}, {1, 2}};
  EXPECT_TRUE(box.Contains(std::vector<double>{0, 2}));
  EXPECT_FALSE(box.Contains(std::vector<double>{-0.1, 1}));
  EXPECT_FALSE(box.Contains(std::vector<double>{0.5}));
  EXPECT_NO_THROW(box.Validate("box"));
  EXPECT_THROW((Bounds{{1}, {0}}.Validate("box")), InputError);
  EXPECT_THROW((Bounds{{}, {}}.Validate("box")), InputError);
}

TEST(Problem, BatchEvaluationMatchesSingleForAnyThreadCount) {
  SumProblem problem;
  Eigen::MatrixXd population = Eigen::MatrixXd::Random(3, 257);
  Eigen::VectorXd one(257), two(257);
  problem.EvaluateBatch(population, one, 1);
  problem.EvaluateBatch(population, two, 2);
  for (int i = 0; i < 257; ++i) {
    const Eigen::VectorXd column = population.col(i);
    EXPECT_EQ(one[i], problem.Evaluate(std::span<const double>(column.data(), 3)));
    EXPECT_EQ(one[i], two[i]);
  }
}

TEST(Problem, BatchEvaluationWorksOnBlocks) {
  SumProblem problem;
  Eigen::MatrixXd population = Eigen::MatrixXd::Random(3, 10);
  Eigen::VectorXd values(4);
  problem.EvaluateBatch(population.middleCols(3, 4), values, 1);
  EXPECT_DOUBLE_EQ(values[0], population(0, 3) + 10 * population(1, 3) + 100 * population(2, 3));
}

TEST(ProblemParameter, ToJsonKeepsEveryFieldInOrder) {
  const nlohmann::json json = ToJson({{"epsilon", "0.1", "-", "weight of the Euclidean term"},
                                      {"theta1", "0", "deg", "the slice"}});
  ASSERT_TRUE(json.is_array());
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[0], (nlohmann::json{{"name", "epsilon"},
                                     {"value", "0.1"},
                                     {"unit", "-"},
                                     {"description", "weight of the Euclidean term"}}));
  EXPECT_EQ(json[1]["name"], "theta1");
  EXPECT_EQ(json[1]["unit"], "deg");
  EXPECT_EQ(ToJson(std::vector<ProblemParameter>{}), nlohmann::json::array());
}

}  // namespace
}  // namespace trajbench
