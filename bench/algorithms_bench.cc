// Algorithm bookkeeping per evaluation, and batch-evaluation scaling with threads.
//
// BM_AlgorithmOnSphere: a whole run of GA, PSO or GWO with the paper's H = 1000 on a trivial
// cost (sphere, 6-D), in ns per evaluation. Compare with BM_SphereBatchThroughEvaluator
// (core_bench.cc), the same evaluations without an algorithm: the difference is the
// algorithm's own cost per evaluation (selection, crossover, moves, replacement, random draws).
//
// BM_ExpensiveBatch: a batch of 1000 evaluations of a costly synthetic function (about 25 us
// each) with 1 and 2 OpenMP threads, to show the parallel batch evaluation scales.
// The same on delta3d, the cost this is meant for: BM_Delta3dBatchThreads (delta_bench.cc).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "bench_support.h"
#include "trajbench/algorithms/ga.h"
#include "trajbench/algorithms/gwo.h"
#include "trajbench/algorithms/pso.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

// The paper's H = 1000 and per-generation sizes, with few generations (the per-evaluation
// cost does not depend on W).
std::unique_ptr<Algorithm> MakePaperSized(int which) {
  switch (which) {
    case 0:
      return MakeGeneticAlgorithm(
          GaOptions{.population = 1000, .generations = 20, .crossovers = 500});
    case 1:
      return MakeParticleSwarm(PsoOptions{.population = 1000, .iterations = 20});
    default:
      return MakeGreyWolf(GwoOptions{.population = 1000, .iterations = 20, .offspring = 1000});
  }
}

void BM_AlgorithmOnSphere(benchmark::State& state) {
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  const auto algorithm = MakePaperSized(static_cast<int>(state.range(0)));
  state.SetLabel(std::string(algorithm->name()));
  RunPerIteration(state, *algorithm, sphere, {.budget = 1000000000});
}
BENCHMARK(BM_AlgorithmOnSphere)
    ->ArgName("ga0_pso1_gwo2")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond);

// A sphere with an artificial inner loop: about 25 us per evaluation, pure and thread-safe.
class ExpensiveSphere final : public Problem {
 public:
  ExpensiveSphere()
      : Problem("expensive", {std::vector<double>(6, -5), std::vector<double>(6, 5)}) {}
  double Evaluate(std::span<const double> x) const override {
    double sum = 0;
    for (int repeat = 0; repeat < 400; ++repeat) {
      for (double v : x) sum += std::sin(v + 1e-3 * repeat) * std::sin(v + 1e-3 * repeat);
    }
    return sum;
  }
};

void BM_ExpensiveBatch(benchmark::State& state) {
  const ExpensiveSphere problem;
  const int threads = static_cast<int>(state.range(0));
  Eigen::MatrixXd population(6, 1000);
  Rng rng(1);
  for (Eigen::Index j = 0; j < population.cols(); ++j)
    for (Eigen::Index i = 0; i < population.rows(); ++i) population(i, j) = rng.Uniform(-5, 5);
  Eigen::VectorXd values(population.cols());
  for (auto _ : state) {
    problem.EvaluateBatch(population, values, threads);
    benchmark::DoNotOptimize(values.data());
  }
  state.SetItemsProcessed(state.iterations() * population.cols());
}
BENCHMARK(BM_ExpensiveBatch)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench
