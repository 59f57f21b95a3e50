#include "trajbench/algorithms/nlopt_baselines.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "trajbench/algorithms/register.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

constexpr NloptMethod kAll[] = {NloptMethod::kCrs2, NloptMethod::kIsres, NloptMethod::kEsch};

// Counts the calls that reach the cost itself.
class CountingSphere final : public Problem {
 public:
  explicit CountingSphere(int dimension)
      : Problem("counting",
                {std::vector<double>(dimension, -5), std::vector<double>(dimension, 5)}) {}
  double Evaluate(std::span<const double> x) const override {
    calls_.fetch_add(1);
    double sum = 0;
    for (double v : x) sum += v * v;
    return sum;
  }
  std::int64_t calls() const { return calls_.load(); }

 private:
  mutable std::atomic<std::int64_t> calls_{0};
};

RunResult RunMethod(NloptMethod method, const Problem& problem, std::int64_t budget,
                    std::uint64_t seed, const NloptOptions& options = {}) {
  auto algorithm = MakeNloptBaseline(method, options);
  Rng rng(seed);
  return algorithm->Run(problem, {.budget = budget}, rng);
}

TEST(NloptBaselines, StopExactlyAtTheBudget) {
  // CRS2 evaluates a few points past maxeval on its own; the wrapper refuses them.
  for (const NloptMethod method : kAll) {
    for (const std::int64_t budget : {1, 2, 25, 71, 333, 2000}) {
      const CountingSphere sphere(4);
      const RunResult result = RunMethod(method, sphere, budget, 1);
      EXPECT_EQ(result.evaluations, budget);
      EXPECT_EQ(sphere.calls(), budget);
      EXPECT_EQ(result.termination, Termination::kBudgetExhausted) << result.message;
    }
  }
}

// A bowl whose minimum, 1 at (1, 1, 1), is away from zero: NLopt's tolerances are relative.
class ShiftedBowl final : public Problem {
 public:
  ShiftedBowl() : Problem("bowl", {{-5, -5, -5}, {5, 5, 5}}) {}
  double Evaluate(std::span<const double> x) const override {
    calls_.fetch_add(1);
    double sum = 1;
    for (double v : x) sum += (v - 1) * (v - 1);
    return sum;
  }
  std::int64_t calls() const { return calls_.load(); }

 private:
  mutable std::atomic<std::int64_t> calls_{0};
};

TEST(NloptBaselines, ReportAToleranceStopAsConvergedWithItsEvaluations) {
  for (const NloptOptions& options :
       {NloptOptions{.xtol_rel = 1e-6}, NloptOptions{.ftol_rel = 1e-10}}) {
    const ShiftedBowl bowl;
    const RunResult result = RunMethod(NloptMethod::kCrs2, bowl, 1000000, 2, options);
    EXPECT_EQ(result.termination, Termination::kConverged);
    EXPECT_LT(result.evaluations, 1000000);
    EXPECT_EQ(result.evaluations, bowl.calls());
    EXPECT_LT(result.best_value, 1 + 1e-6);
  }
}

// NaN on one half of the box, the sphere on the other.
class HalfNan final : public Problem {
 public:
  HalfNan() : Problem("half_nan", {{-5, -5}, {5, 5}}) {}
  double Evaluate(std::span<const double> x) const override {
    if (x[0] < 0) return std::numeric_limits<double>::quiet_NaN();
    return (x[0] - 1) * (x[0] - 1) + x[1] * x[1];
  }
};

TEST(NloptBaselines, TreatNanAsALargeCost) {
  const HalfNan problem;
  for (const NloptMethod method : kAll) {
    const RunResult result = RunMethod(method, problem, 3000, 3);
    EXPECT_EQ(result.termination, Termination::kBudgetExhausted) << result.message;
    EXPECT_EQ(result.evaluations, 3000);
    EXPECT_TRUE(std::isfinite(result.best_value));
    EXPECT_GE(result.best_point[0], 0.0);
    EXPECT_LT(result.best_value, 0.1);
  }
}

class Exploding final : public Problem {
 public:
  Exploding() : Problem("exploding", {{0}, {1}}) {}
  double Evaluate(std::span<const double> x) const override {
    if (x[0] > 0.0) throw std::runtime_error("the cost exploded");
    return 0;
  }
};

TEST(NloptBaselines, ReportAFailingCostWithItsMessage) {
  const Exploding problem;
  for (const NloptMethod method : kAll) {
    const RunResult result = RunMethod(method, problem, 100, 4);
    EXPECT_EQ(result.termination, Termination::kFailed);
    EXPECT_EQ(result.message, "the cost exploded");
  }
}

TEST(NloptBaselines, AreSeededInTheThreadThatRunsThem) {
  const TestFunctionProblem rastrigin(TestFunction::kRastrigin, 4);
  for (const NloptMethod method : kAll) {
    const RunResult here = RunMethod(method, rastrigin, 2000, 5);
    RunResult there;
    std::thread([&] { there = RunMethod(method, rastrigin, 2000, 5); }).join();
    EXPECT_EQ(here.trace, there.trace);
    EXPECT_EQ(here.best_point, there.best_point);
  }
}

TEST(NloptBaselines, UseTheirPopulationOption) {
  const TestFunctionProblem rastrigin(TestFunction::kRastrigin, 4);
  for (const NloptMethod method : kAll) {
    EXPECT_NE(RunMethod(method, rastrigin, 2000, 6, {.population = 15}).trace,
              RunMethod(method, rastrigin, 2000, 6).trace);
  }
}

TEST(NloptBaselines, AreRegisteredWithValidatedOptions) {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  for (const char* name : {"crs2", "isres", "esch"}) {
    EXPECT_EQ(registry.Create(name)->name(), name);
    try {
      registry.Create(name, {{"population", -1}});
      ADD_FAILURE() << name << " accepted population -1";
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()), std::string(name) + ".population = -1: must be >= 0");
    }
  }
}

}  // namespace
}  // namespace trajbench
