#include "trajbench/algorithms/gwo.h"

#include <gtest/gtest.h>

#include "trajbench/algorithms/register.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

TEST(GreyWolf, HasThePapersDefaults) {
  const GwoOptions defaults;
  EXPECT_EQ(defaults.population, 1000);
  EXPECT_EQ(defaults.iterations, 250);
  EXPECT_EQ(defaults.offspring, 1000);
  EXPECT_EQ(MakeGreyWolf(defaults)->EvaluationsPerRun(6), 1000 + 1000 * 250);
}

TEST(GreyWolf, RunsItsIterationsInHPlusSWEvaluations) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 4);
  const auto gwo = MakeGreyWolf({.population = 15, .iterations = 8, .offspring = 6});
  Rng rng(1);
  const RunResult result = gwo->Run(sphere, {.budget = 100000}, rng);
  EXPECT_EQ(result.termination, Termination::kIterationLimit);
  EXPECT_EQ(result.evaluations, 15 + 6 * 8);
}

// Mirjalili's update around leaders that coincide: with a = 2 (1 - t / W), the candidates of
// the last iterations (a near 0) land near the leaders, so on a 1-D problem with a single
// basin the pack contracts onto its best.
TEST(GreyWolf, ContractsOntoItsLeaders) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 1);
  const auto gwo = MakeGreyWolf({.population = 5, .iterations = 60, .offspring = 5});
  Rng rng(2);
  const RunResult result = gwo->Run(sphere, {.budget = 100000}, rng);
  EXPECT_LT(result.best_value, 1e-8);
}

TEST(GreyWolf, PutsTheStartPointIntoItsFirstPack) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 3);
  const auto gwo = MakeGreyWolf({.population = 8, .iterations = 3, .offspring = 4});
  Evaluator evaluator(sphere, 8);
  Rng rng(3);
  const std::vector<double> start{0, 0, 0};
  SearchContext context{evaluator, sphere.bounds(), rng, start};
  EXPECT_THROW(gwo->Minimize(context), BudgetExhausted);
  EXPECT_EQ(evaluator.best_value(), 0.0);
}

TEST(GreyWolf, RefusesBadOptionsByName) {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  try {
    registry.Create("gwo", {{"population", 2}});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "gwo.population = 2: must be >= 3");
  }
  EXPECT_THROW(registry.Create("gwo", {{"offspring", 0}}), InputError);
}

}  // namespace
}  // namespace trajbench
