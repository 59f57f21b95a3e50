#include "trajbench/core/problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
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

// Counts the shares EvaluateBatch hands out; each value is its column's index.
class ShareCountingProblem final : public Problem {
 public:
  ShareCountingProblem() : Problem("shares", {{0}, {1}}) {}
  double Evaluate(std::span<const double>) const override { return -1; }
  mutable std::atomic<int> shares{0};

 protected:
  void EvaluateColumns(const Eigen::Ref<const Eigen::MatrixXd>&, Eigen::Index begin,
                       Eigen::Index end, double* values) const override {
    ++shares;
    for (Eigen::Index i = begin; i < end; ++i) values[i] += static_cast<double>(i + 1);
  }
};

TEST(Problem, BatchGivesEachColumnToOneShare) {
  // Contiguous shares, one per thread and never more than columns; a thread count below 1
  // runs one share. Each value is written exactly once (values start at 0, += index + 1).
  for (const int threads : {-1, 0, 1, 2, 3, 64}) {
    for (const Eigen::Index count : {0, 1, 2, 7, 100}) {
      ShareCountingProblem problem;
      const Eigen::MatrixXd population = Eigen::MatrixXd::Zero(1, count);
      Eigen::VectorXd values = Eigen::VectorXd::Zero(count);
      problem.EvaluateBatch(population, values, threads);
      const Eigen::Index team = std::max<Eigen::Index>(1, std::min<Eigen::Index>(threads, count));
      EXPECT_EQ(problem.shares, count == 0 ? 0 : team) << threads << " threads, " << count;
      for (Eigen::Index i = 0; i < count; ++i) EXPECT_EQ(values[i], static_cast<double>(i + 1));
    }
  }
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
