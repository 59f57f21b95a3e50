// The trajectory tasks: the cost of one evaluation of F' (fast voxel walk with early exit,
// against the paper-style reference that collects B in a std::set), and the time to build each
// task (workspace A_P, A'_P and the transfer to A_theta).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "trajbench/algorithms/ga.h"
#include "trajbench/algorithms/gwo.h"
#include "trajbench/algorithms/pso.h"
#include "trajbench/core/rng.h"
#include "trajbench/harness/registries.h"
#include "trajbench/problems/detail/reference_cost.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {
namespace {

constexpr int kCandidates = 1024;

const TrajectoryProblem& Task(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Problem>> tasks;
  auto& task = tasks[name];
  if (!task) task = Registries::Builtin().problems.Create(name);
  return dynamic_cast<const TrajectoryProblem&>(*task);
}

// A good solution to start the near-optimal candidates from: the best of a seeded random
// local search (uniform samples, then Gaussian steps around the best that shrink).
std::vector<double> GoodSolution(const Problem& problem) {
  Rng rng(7);
  const Bounds& b = problem.bounds();
  const int d = problem.dimension();
  std::vector<double> best(d), x(d);
  double best_value = std::numeric_limits<double>::infinity();
  constexpr int kEvaluations = 200000;
  for (int it = 0; it < kEvaluations; ++it) {
    const bool explore = it < kEvaluations / 3;
    const double scale = 0.03 * (1.0 - static_cast<double>(it) / kEvaluations) + 0.002;
    for (int i = 0; i < d; ++i) {
      x[i] = explore ? rng.Uniform(b.lower[i], b.upper[i])
                     : std::clamp(best[i] + rng.Normal() * scale * (b.upper[i] - b.lower[i]),
                                  b.lower[i], b.upper[i]);
    }
    const double value = problem.Evaluate(x);
    if (value < best_value) {
      best_value = value;
      best = x;
    }
  }
  return best;
}

// Column j is candidate j: uniform in the bounds, or the good solution plus N(0, 1%) noise.
Eigen::MatrixXd Candidates(const Problem& problem, bool near_optimal) {
  Rng rng(near_optimal ? 11 : 12);
  const Bounds& b = problem.bounds();
  const std::vector<double> good = near_optimal ? GoodSolution(problem) : std::vector<double>{};
  Eigen::MatrixXd population(problem.dimension(), kCandidates);
  for (int j = 0; j < kCandidates; ++j) {
    for (int i = 0; i < problem.dimension(); ++i) {
      const double span = b.upper[i] - b.lower[i];
      population(i, j) = near_optimal ? good[i] + rng.Normal(0.0, 0.01 * span)
                                      : rng.Uniform(b.lower[i], b.upper[i]);
    }
  }
  return population;
}

template <int Dim>
double ReferenceCost(const TrajectoryProblem& problem, std::span<const double> x) {
  return detail::ReferencePenalisedCost<Dim>(
      dynamic_cast<const GridTrajectoryProblem<Dim>&>(problem), x);
}

// args: task index, near-optimal (0/1), reference (0/1).
void BM_TrajectoryCost(benchmark::State& state) {
  static const char* kTasks[] = {"delta2d", "delta3d", "maze2d"};
  const TrajectoryProblem& problem = Task(kTasks[state.range(0)]);
  const bool near_optimal = state.range(1) != 0, reference = state.range(2) != 0;
  static std::map<std::pair<long, bool>, Eigen::MatrixXd> cache;
  auto& population = cache[{state.range(0), near_optimal}];
  if (population.size() == 0) population = Candidates(problem, near_optimal);
  const int dim = problem.dimension();
  int feasible = 0;
  for (int j = 0; j < kCandidates; ++j)
    feasible += problem.IsFeasible({population.col(j).data(), static_cast<std::size_t>(dim)});
  // The walk itself: the verdict memo would answer every segment of these fixed candidates
  // after its first evaluation (BM_AlgorithmOnTask measures it where it applies).
  const auto evaluate = [&](std::span<const double> x) {
    if (!reference) {
      return problem.space_dimension() == 2
                 ? dynamic_cast<const GridTrajectoryProblem<2>&>(problem).EvaluateWithoutMemo(x)
                 : dynamic_cast<const GridTrajectoryProblem<3>&>(problem).EvaluateWithoutMemo(x);
    }
    return problem.space_dimension() == 2 ? ReferenceCost<2>(problem, x)
                                          : ReferenceCost<3>(problem, x);
  };
  for (auto _ : state) {
    double sum = 0.0;
    for (int j = 0; j < kCandidates; ++j)
      sum += evaluate({population.col(j).data(), static_cast<std::size_t>(dim)});
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(std::string(kTasks[state.range(0)]) +
                 (near_optimal ? " near-optimal" : " uniform") +
                 (reference ? " reference(std::set)" : " fast"));
  // Seconds per evaluation, printed with an SI prefix ("1.4u" = 1.4 microseconds).
  state.counters["per_eval"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kCandidates,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["feasible"] = static_cast<double>(feasible) / kCandidates;
}
BENCHMARK(BM_TrajectoryCost)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 1}})
    ->ArgNames({"task", "near", "ref"})
    ->Unit(benchmark::kMicrosecond);

// A whole run of GA, PSO or GWO on a task, one thread, with the paper's maze sizes
// (H 2000, S_GA = H / 2, S_GWO = H) and few generations: F' as the algorithms call it,
// through the verdict memo (the GA's children meet most of their parents' segments again,
// PSO and GWO move every vertex). Per evaluation, the algorithm's own work included.
// args: task index, algorithm (0 GA, 1 PSO, 2 GWO).
void BM_AlgorithmOnTask(benchmark::State& state) {
  static const char* kTasks[] = {"delta2d", "delta3d", "maze2d"};
  const TrajectoryProblem& problem = Task(kTasks[state.range(0)]);
  std::unique_ptr<Algorithm> algorithm;
  switch (state.range(1)) {
    case 0:
      algorithm = MakeGeneticAlgorithm(
          GaOptions{.population = 2000, .generations = 10, .crossovers = 1000});
      break;
    case 1:
      algorithm = MakeParticleSwarm(PsoOptions{.population = 2000, .iterations = 10});
      break;
    default:
      algorithm = MakeGreyWolf(GwoOptions{.population = 2000, .iterations = 10, .offspring = 2000});
  }
  std::int64_t evaluations = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Rng rng(seed++);
    const RunResult result = algorithm->Run(problem, {.budget = 1000000000, .threads = 1}, rng);
    evaluations += result.evaluations;
    benchmark::DoNotOptimize(result.best_value);
  }
  state.SetLabel(std::string(kTasks[state.range(0)]) + " " + std::string(algorithm->name()));
  state.counters["per_eval"] = benchmark::Counter(
      static_cast<double>(evaluations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AlgorithmOnTask)
    ->ArgsProduct({{0, 1, 2}, {0, 1, 2}})
    ->ArgNames({"task", "algo"})
    ->Unit(benchmark::kMillisecond);

// Building a task from its default options; args: task index, threads.
void BM_BuildTask(benchmark::State& state) {
  static const char* kTasks[] = {"delta2d", "delta3d", "maze2d"};
  const std::string name = kTasks[state.range(0)];
  nlohmann::json options = nlohmann::json::object();
  if (name != "maze2d") options["threads"] = state.range(1);
  for (auto _ : state) {
    auto problem = Registries::Builtin().problems.Create(name, options);
    benchmark::DoNotOptimize(problem.get());
  }
  state.SetLabel(name + (name == "maze2d" ? "" : ", threads " + std::to_string(state.range(1))));
}
BENCHMARK(BM_BuildTask)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 1})
    ->ArgNames({"task", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Batch evaluation of delta3d with 1 and 2 OpenMP threads (wall time): how a population's
// evaluation scales on the real cost. arg: threads.
void BM_Delta3dBatchThreads(benchmark::State& state) {
  const TrajectoryProblem& task = Task("delta3d");
  static const Eigen::MatrixXd population = Candidates(task, /*near_optimal=*/false);
  Eigen::VectorXd values(population.cols());
  for (auto _ : state) {
    task.EvaluateBatch(population, values, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(values.data());
  }
  state.SetItemsProcessed(state.iterations() * population.cols());
}
BENCHMARK(BM_Delta3dBatchThreads)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime();

}  // namespace
}  // namespace trajbench
