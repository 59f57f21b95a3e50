#include "trajbench/algorithms/random_search.h"

#include <gtest/gtest.h>

#include "trajbench/algorithms/register.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

RunResult RunRandom(std::uint64_t seed, std::int64_t budget, int batch = 100, int threads = 1) {
  TestFunctionProblem sphere(TestFunction::kSphere, 4);
  const auto search = MakeRandomSearch({.batch = batch});
  Rng rng(seed);
  return search->Run(sphere, {.budget = budget, .threads = threads}, rng);
}

TEST(RandomSearch, NeverExceedsItsBudget) {
  for (std::int64_t budget : {1, 99, 100, 101, 1234}) {
    const RunResult result = RunRandom(5, budget, 100);
    EXPECT_EQ(result.evaluations, budget);
    EXPECT_EQ(result.termination, Termination::kBudgetExhausted);
  }
}

TEST(RandomSearch, IsDeterministicForASeedAndThreadCount) {
  const RunResult a = RunRandom(5, 5000, 100, 1);
  const RunResult b = RunRandom(5, 5000, 100, 2);
  EXPECT_EQ(a.best_value, b.best_value);
  EXPECT_EQ(a.best_point, b.best_point);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_NE(a.best_value, RunRandom(6, 5000).best_value);
}

TEST(RandomSearch, ImprovesWithBudget) {
  TestFunctionProblem sphere(TestFunction::kSphere, 4);
  const RunResult result = RunRandom(5, 20000);
  EXPECT_LT(result.best_value, 1.0);
  EXPECT_TRUE(sphere.bounds().Contains(result.best_point));
  EXPECT_DOUBLE_EQ(sphere.Evaluate(result.best_point), result.best_value);
}

TEST(RandomSearch, IsRegistered) {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  EXPECT_EQ(registry.Names().front(), "random");
  EXPECT_THROW(registry.Create("random", {{"batch", 0}}), InputError);
}

}  // namespace
}  // namespace trajbench
