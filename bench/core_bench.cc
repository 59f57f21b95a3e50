// Framework overhead: batch evaluation of a trivial problem, so that the cost of the
// bookkeeping (budget, best tracking, trace) is visible next to the cost itself.
#include <benchmark/benchmark.h>

#include <vector>

#include "trajbench/core/evaluator.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

Eigen::MatrixXd RandomPopulation(const Problem& problem, int count) {
  Rng rng(1);
  Eigen::MatrixXd population(problem.dimension(), count);
  for (Eigen::Index j = 0; j < population.cols(); ++j)
    for (Eigen::Index i = 0; i < population.rows(); ++i)
      population(i, j) = rng.Uniform(problem.bounds().lower[i], problem.bounds().upper[i]);
  return population;
}

// The problem's own batch evaluation: the floor.
void BM_SphereBatch(benchmark::State& state) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  const Eigen::MatrixXd population = RandomPopulation(sphere, 1000);
  Eigen::VectorXd values(population.cols());
  for (auto _ : state) {
    sphere.EvaluateBatch(population, values, 1);
    benchmark::DoNotOptimize(values.data());
  }
  state.SetItemsProcessed(state.iterations() * population.cols());
}
BENCHMARK(BM_SphereBatch);

// Through the Evaluator, as every algorithm evaluates: adds budget and best tracking.
void BM_SphereBatchThroughEvaluator(benchmark::State& state) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  const Eigen::MatrixXd population = RandomPopulation(sphere, 1000);
  Eigen::VectorXd values(population.cols());
  Evaluator evaluator(sphere, std::numeric_limits<std::int64_t>::max());
  for (auto _ : state) {
    evaluator.EvaluateBatch(population, values);
    benchmark::DoNotOptimize(values.data());
  }
  state.SetItemsProcessed(state.iterations() * population.cols());
}
BENCHMARK(BM_SphereBatchThroughEvaluator);

// The random stream's own cost: `range(0)` draws from one engine, each made a double in [0, 1)
// as the algorithms make them, stored (no sum, whose chain of additions would be timed
// instead). GWO takes 36 per evaluation in 6-D (two per leader per coordinate) from one serial
// stream whose order is part of every result: a floor under its overhead (docs/performance.md).
void BM_RngDraws(benchmark::State& state) {
  Rng rng(1);
  std::vector<double> draws(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    for (double& draw : draws) draw = rng.Uniform();
    benchmark::DoNotOptimize(draws.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RngDraws)->Arg(36);

}  // namespace
}  // namespace trajbench

// BENCHMARK_MAIN, but an unknown flag is bad input (exit 2, as every trajbench program), not 1.
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
