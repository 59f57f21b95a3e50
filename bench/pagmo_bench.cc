// pagmo2's sga, pso and gwo, alone and through trajbench, next to the in-house GA, PSO and GWO
// (BM_AlgorithmOnSphere in algorithms_bench.cc): the same sphere (6-D), population 1000 and 20
// generations, i.e. 21 000 evaluations per run for each of the nine, in ns per evaluation.
//
// BM_PagmoAlone: pagmo's own problem (a sphere UDP), pagmo's own population; no trajbench.
// BM_PagmoThroughTrajbench: the registry's pagmo-sga, pagmo-pso, pagmo-gwo, every evaluation
// through the Evaluator (budget 21 000). The difference is what the wrappers add per evaluation.
#include <benchmark/benchmark.h>

#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include "bench_support.h"
#include "trajbench/algorithms/register.h"
#include "trajbench/core/rng.h"
#include "trajbench/problems/benchmark_functions.h"

namespace trajbench {
namespace {

constexpr unsigned kPopulation = 1000;
constexpr unsigned kGenerations = 20;
constexpr std::int64_t kEvaluations = std::int64_t{kPopulation} * (kGenerations + 1);
const char* const kNames[] = {"sga", "pso", "gwo"};

// The 6-D sphere on [-5.12, 5.12]^6 (trajbench's box for it) as a plain pagmo problem.
struct PagmoSphere {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    double sum = 0;
    for (const double v : x) sum += v * v;
    return {sum};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(6, -5.12), pagmo::vector_double(6, 5.12)};
  }
};

pagmo::population Evolve(int which, pagmo::population population, unsigned seed) {
  switch (which) {
    case 0:
      return pagmo::sga(kGenerations, 0.9, 1.0, 0.02, 1.0, 2u, "exponential", "polynomial",
                        "tournament", seed)
          .evolve(std::move(population));
    case 1:
      return pagmo::pso(kGenerations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)
          .evolve(std::move(population));
    default:
      return pagmo::gwo(kGenerations, seed).evolve(std::move(population));
  }
}

void BM_PagmoAlone(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  state.SetLabel(kNames[which]);
  std::int64_t evaluations = 0;
  unsigned seed = 1;
  for (auto _ : state) {
    pagmo::population population(pagmo::problem(PagmoSphere{}), kPopulation, seed);
    population = Evolve(which, std::move(population), seed++);
    evaluations += static_cast<std::int64_t>(population.get_problem().get_fevals());
    benchmark::DoNotOptimize(population.champion_f());
  }
  ReportPerEvaluation(state, evaluations);
}
BENCHMARK(BM_PagmoAlone)
    ->ArgName("sga0_pso1_gwo2")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond);

void BM_PagmoThroughTrajbench(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  AlgorithmRegistry registry("algorithm");
  RegisterBuiltinAlgorithms(registry);
  const auto algorithm =
      registry.Create(std::string("pagmo-") + kNames[which], {{"population", kPopulation}});
  state.SetLabel(std::string(algorithm->name()));
  const TestFunctionProblem sphere(TestFunction::kSphere, 6);
  RunPerIteration(state, *algorithm, sphere, {.budget = kEvaluations});
}
BENCHMARK(BM_PagmoThroughTrajbench)
    ->ArgName("sga0_pso1_gwo2")
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench
