#include "trajbench/algorithms/ga.h"

#include <gtest/gtest.h>

#include <bit>
#include <mutex>
#include <set>

#include "algorithms/src/gray_code.h"
#include "trajbench/algorithms/register.h"
#include "trajbench/core/error.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

// Records every point it evaluates (thread-safe, for any thread count).
class RecordingProblem final : public Problem {
 public:
  explicit RecordingProblem(Bounds bounds) : Problem("recording", std::move(bounds)) {}
  double Evaluate(std::span<const double> x) const override {
    std::lock_guard lock(mutex_);
    points_.emplace_back(x.begin(), x.end());
    double sum = 0;
    for (double v : x) sum += (v - 0.3) * (v - 0.3);
    return sum;
  }
  const std::vector<std::vector<double>>& points() const { return points_; }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<std::vector<double>> points_;
};

TEST(GrayCode, RoundTripsAndStepsOneBitBetweenNeighbours) {
  for (std::uint64_t level = 0; level < 5000; ++level) {
    EXPECT_EQ(FromGray(ToGray(level)), level);
    EXPECT_EQ(std::popcount(ToGray(level) ^ ToGray(level + 1)), 1) << level;
  }
  const std::uint64_t top = (std::uint64_t{1} << 25) - 1;
  EXPECT_EQ(FromGray(ToGray(top)), top);
  EXPECT_EQ(ToGray(0b1011), 0b1110u);  // 11 -> 1110, the textbook example
}

TEST(GeneticAlgorithm, HasThePapersDefaults) {
  const GaOptions defaults;
  EXPECT_EQ(defaults.population, 1000);
  EXPECT_EQ(defaults.generations, 250);
  EXPECT_EQ(defaults.crossovers, 500);
  EXPECT_EQ(defaults.bits, 25);
  EXPECT_EQ(defaults.mutation, 0.7);
  EXPECT_EQ(MakeGeneticAlgorithm(defaults)->EvaluationsPerRun(6), 1000 + 2 * 500 * 250);
}

TEST(GeneticAlgorithm, RunsItsGenerationsInHPlus2SWEvaluations) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 3);
  const auto ga = MakeGeneticAlgorithm({.population = 20, .generations = 7, .crossovers = 5});
  Rng rng(1);
  const RunResult result = ga->Run(sphere, {.budget = 100000}, rng);
  EXPECT_EQ(result.termination, Termination::kIterationLimit);
  EXPECT_EQ(result.evaluations, 20 + 2 * 5 * 7);
  EXPECT_EQ(ga->EvaluationsPerRun(3), result.evaluations);
}

TEST(GeneticAlgorithm, EvaluatesOnlyTheGLevelsOfEachParameter) {
  // 2 bits: g = 4 levels, spread over [0, 3] ends included, so every coordinate is an integer.
  RecordingProblem problem({{0, 0}, {3, 3}});
  const auto ga =
      MakeGeneticAlgorithm({.population = 10, .generations = 20, .crossovers = 5, .bits = 2});
  Rng rng(2);
  ga->Run(problem, {.budget = 100000}, rng);
  std::set<double> seen;
  for (const auto& point : problem.points()) seen.insert(point.begin(), point.end());
  EXPECT_EQ(seen, (std::set<double>{0, 1, 2, 3}));
}

TEST(GeneticAlgorithm, PutsTheStartPointIntoItsFirstPopulation) {
  RecordingProblem problem({{0, 0}, {1, 1}});
  const auto ga = MakeGeneticAlgorithm({.population = 10, .generations = 3, .crossovers = 2});
  Evaluator evaluator(problem, 10);  // the first population only
  Rng rng(3);
  const std::vector<double> start{0.3, 0.3};
  SearchContext context{evaluator, problem.bounds(), rng, start};
  EXPECT_THROW(ga->Minimize(context), BudgetExhausted);
  EXPECT_EQ(evaluator.best_point(), start);
  EXPECT_EQ(evaluator.best_value(), 0.0);
}

TEST(GeneticAlgorithm, MutationInvertsOneBitOfAnOffspring) {
  // A single-bit chromosome has no crossover point, so offspring copy their parents and only
  // mutation can create a level the first population lacks.
  const auto run = [](double mutation, std::uint64_t seed) {
    auto problem = std::make_unique<RecordingProblem>(Bounds{{0}, {1}});
    const auto ga = MakeGeneticAlgorithm(
        {.population = 2, .generations = 30, .crossovers = 1, .bits = 1, .mutation = mutation});
    Rng rng(seed);
    ga->Run(*problem, {.budget = 100000}, rng);
    return problem;
  };
  int uniform_starts = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto mutated = run(1.0, seed);
    std::set<double> seen;
    for (const auto& point : mutated->points()) seen.insert(point[0]);
    EXPECT_EQ(seen.size(), 2u) << "seed " << seed;

    const auto unmutated = run(0.0, seed);
    const auto& points = unmutated->points();
    if (points[0] != points[1]) continue;  // the first population already has both levels
    ++uniform_starts;
    for (const auto& point : points) EXPECT_EQ(point, points[0]) << "seed " << seed;
  }
  EXPECT_GT(uniform_starts, 0);
}

TEST(GeneticAlgorithm, RefusesBadOptionsByName) {
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  const auto message = [&](const nlohmann::json& options) {
    try {
      registry.Create("ga", options);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({{"population", 0}}), "ga.population = 0: must be >= 2");
  EXPECT_EQ(message({{"mutation", 1.5}}), "ga.mutation = 1.5: must be in [0, 1]");
  EXPECT_EQ(message({{"bits", 64}}), "ga.bits = 64: must be in [1, 52]");
  EXPECT_EQ(message({{"crossovers", 0}}), "ga.crossovers = 0: must be >= 1");
}

}  // namespace
}  // namespace trajbench
