// The trajectory tasks: the cost of one evaluation of F' (fast voxel walk with early exit,
// against the paper-style reference that collects B in a std::set), and the time to build each
// task (workspace A_P, A'_P and the transfer to A_theta).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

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
  const auto evaluate = [&](std::span<const double> x) {
    if (!reference) return problem.Evaluate(x);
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

}  // namespace
}  // namespace trajbench
