#include "trajbench/problems/benchmark_functions.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "trajbench/problems/register.h"

namespace trajbench {
namespace {

TEST(TestFunctions, KnownOptimaEvaluateToZero) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  for (const char* name : {"sphere", "rastrigin", "rosenbrock", "ackley"}) {
    const auto problem = registry.Create(name, {{"dimension", 5}});
    ASSERT_TRUE(problem->known_optimum()) << name;
    EXPECT_EQ(problem->dimension(), 5);
    EXPECT_NEAR(problem->Evaluate(*problem->known_optimum()), 0.0, 1e-12) << name;
    EXPECT_EQ(problem->best_known_value(), 0.0);
    EXPECT_TRUE(problem->bounds().Contains(*problem->known_optimum()));
  }
}

TEST(TestFunctions, ValuesAwayFromTheOptimum) {
  // Reference values by hand: sphere(1,2) = 5; rastrigin(1,1) = 2 (cos 2pi = 1);
  // rosenbrock(0,0) = 1; ackley(1,1) = -20 e^-0.2 - e^1 + 20 + e = 3.6253849384403627
  // (python3 -c "import math; print(-20*math.exp(-0.2)-math.e+20+math.e)").
  const std::vector<double> one_two{1, 2}, ones{1, 1}, zeros{0, 0};
  EXPECT_DOUBLE_EQ(TestFunctionProblem(TestFunction::kSphere, 2).Evaluate(one_two), 5.0);
  EXPECT_NEAR(TestFunctionProblem(TestFunction::kRastrigin, 2).Evaluate(ones), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(TestFunctionProblem(TestFunction::kRosenbrock, 2).Evaluate(zeros), 1.0);
  EXPECT_NEAR(TestFunctionProblem(TestFunction::kAckley, 2).Evaluate(ones), 3.6253849384403627,
              1e-12);
}

TEST(TestFunctions, BatchValuesAreEvaluatesToTheBit) {
  // The batch loop inlines the cost (EvaluateColumns): the same expression, so the same bits,
  // for every function, dimension, thread count and a block of a larger matrix.
  for (const TestFunction function : {TestFunction::kSphere, TestFunction::kRastrigin,
                                      TestFunction::kRosenbrock, TestFunction::kAckley}) {
    for (const int dimension : {1, 2, 6}) {
      const TestFunctionProblem problem(function, dimension);
      const Eigen::MatrixXd points = 4.0 * Eigen::MatrixXd::Random(dimension, 101);
      for (const int threads : {1, 2, 3}) {
        Eigen::VectorXd values(97);
        problem.EvaluateBatch(points.middleCols(3, 97), values, threads);
        for (Eigen::Index i = 0; i < 97; ++i) {
          const Eigen::VectorXd x = points.col(3 + i);
          EXPECT_EQ(std::bit_cast<std::uint64_t>(values[i]),
                    std::bit_cast<std::uint64_t>(
                        problem.Evaluate({x.data(), static_cast<std::size_t>(x.size())})))
              << problem.name() << " d " << dimension << " threads " << threads << " point " << i;
        }
      }
    }
  }
}

TEST(TestFunctions, DimensionOptionIsValidated) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  EXPECT_THROW(registry.Create("sphere", {{"dimension", 0}}), InputError);
}

}  // namespace
}  // namespace trajbench
