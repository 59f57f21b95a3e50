#include "trajbench/algorithms/pso.h"

#include <gtest/gtest.h>

#include "trajbench/algorithms/register.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

std::string CreateError(const nlohmann::json& options) {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  try {
    registry.Create("pso", options);
  } catch (const InputError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(ParticleSwarm, HasThePapersDefaults) {
  const PsoOptions defaults;
  EXPECT_EQ(defaults.population, 1000);
  EXPECT_EQ(defaults.iterations, 250);
  EXPECT_EQ(defaults.groups, 2);
  EXPECT_EQ(defaults.alpha, 0.7);
  EXPECT_EQ(defaults.beta, 1.4);
  EXPECT_EQ(defaults.gamma, 1.4);
  EXPECT_EQ(MakeParticleSwarm(defaults)->EvaluationsPerRun(6), 1000 * 251);
}

TEST(ParticleSwarm, RunsItsIterationsInHTimesWPlusOneEvaluations) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 4);
  const auto pso = MakeParticleSwarm({.population = 12, .iterations = 9});
  Rng rng(1);
  const RunResult result = pso->Run(sphere, {.budget = 100000}, rng);
  EXPECT_EQ(result.termination, Termination::kIterationLimit);
  EXPECT_EQ(result.evaluations, 12 * 10);
}

// The last evaluation that improved the best, in a run of `options` on sphere.
std::int64_t LastImprovement(const PsoOptions& options) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 4);
  const auto pso = MakeParticleSwarm(options);
  Rng rng(2);
  return pso->Run(sphere, {.budget = 100000}, rng).trace.back().evaluations;
}

TEST(ParticleSwarm, MovesOnlyByTheTermsOfEquationNine) {
  // No inertia and no pulls: velocities stay zero (they start at zero), nothing moves, and
  // nothing improves after the first swarm.
  EXPECT_LE(
      LastImprovement({.population = 10, .iterations = 20, .alpha = 0, .beta = 0, .gamma = 0}), 10);
  // Every particle its own group and no swarm pull: each is pulled toward its own best, where
  // it already is, so again nothing moves.
  EXPECT_LE(LastImprovement({.population = 10, .iterations = 20, .groups = 10, .gamma = 0}), 10);
  // One group and the group pull: the swarm moves toward its best and keeps improving.
  EXPECT_GT(LastImprovement({.population = 10, .iterations = 20, .groups = 1, .gamma = 0}), 10);
  // Every particle its own group, but the swarm pull: the swarm moves too.
  EXPECT_GT(LastImprovement({.population = 10, .iterations = 20, .groups = 10, .beta = 0}), 10);
}

TEST(ParticleSwarm, PutsTheStartPointIntoItsFirstSwarm) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 3);
  const auto pso = MakeParticleSwarm({.population = 8, .iterations = 3});
  Evaluator evaluator(sphere, 8);
  Rng rng(3);
  const std::vector<double> start{0, 0, 0};
  SearchContext context{evaluator, sphere.bounds(), rng, start};
  EXPECT_THROW(pso->Minimize(context), BudgetExhausted);
  EXPECT_EQ(evaluator.best_value(), 0.0);
}

TEST(ParticleSwarm, RefusesBadOptionsByName) {
  EXPECT_EQ(CreateError({{"groups", 0}}), "pso.groups = 0: must be >= 1");
  EXPECT_EQ(CreateError({{"population", 0}}), "pso.population = 0: must be >= 1");
  EXPECT_EQ(CreateError({{"alpha", -0.1}}), "pso.alpha = -0.1: must be in [0, 2]");
  EXPECT_EQ(CreateError({{"population", 4}, {"groups", 5}}),
            "pso: groups = 5: must be <= population (4)");
}

}  // namespace
}  // namespace trajbench
