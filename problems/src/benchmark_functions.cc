#include "trajbench/problems/benchmark_functions.h"

#include <cmath>
#include <numbers>

namespace trajbench {
namespace {

struct FunctionInfo {
  TestFunction function;
  const char* name;
  const char* description;
  double lower, upper;  // the usual box, the same on every axis
  double optimum_coordinate;
};

constexpr FunctionInfo kFunctions[] = {
    {TestFunction::kSphere, "sphere", "sum of squares; unimodal, optimum 0 at the origin", -5.12,
     5.12, 0.0},
    {TestFunction::kRastrigin, "rastrigin", "Rastrigin: highly multimodal, optimum 0 at the origin",
     -5.12, 5.12, 0.0},
    {TestFunction::kRosenbrock, "rosenbrock",
     "Rosenbrock's curved valley, optimum 0 at (1, ..., 1)", -5.0, 10.0, 1.0},
    {TestFunction::kAckley, "ackley",
     "Ackley: multimodal with a flat outer region, optimum 0 "
     "at the origin",
     -32.768, 32.768, 0.0},
};

const FunctionInfo& Info(TestFunction function) {
  for (const auto& info : kFunctions) {
    if (info.function == function) return info;
  }
  return kFunctions[0];
}

Bounds Box(TestFunction function, int dimension) {
  const auto& info = Info(function);
  return {std::vector<double>(dimension, info.lower), std::vector<double>(dimension, info.upper)};
}

// The cost of one function, for Evaluate and the batch loop alike (the same expression, so
// the same value).
template <TestFunction F>
double CostOf(std::span<const double> x) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double d = static_cast<double>(x.size());
  double sum = 0.0;
  if constexpr (F == TestFunction::kSphere) {
    for (double v : x) sum += v * v;
    return sum;
  } else if constexpr (F == TestFunction::kRastrigin) {
    for (double v : x) sum += v * v - 10.0 * std::cos(kTwoPi * v);
    return 10.0 * d + sum;
  } else if constexpr (F == TestFunction::kRosenbrock) {
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      const double a = x[i + 1] - x[i] * x[i];
      const double b = 1.0 - x[i];
      sum += 100.0 * a * a + b * b;
    }
    return sum;
  } else {
    double cosines = 0.0;
    for (double v : x) {
      sum += v * v;
      cosines += std::cos(kTwoPi * v);
    }
    return -20.0 * std::exp(-0.2 * std::sqrt(sum / d)) - std::exp(cosines / d) + 20.0 +
           std::numbers::e;
  }
}

template <TestFunction F>
void CostOfColumns(const Eigen::Ref<const Eigen::MatrixXd>& population, Eigen::Index begin,
                   Eigen::Index end, double* values) {
  const auto dim = static_cast<std::size_t>(population.rows());
  for (Eigen::Index i = begin; i < end; ++i) {
    values[i] = CostOf<F>(std::span<const double>(population.col(i).data(), dim));
  }
}

}  // namespace

TestFunctionProblem::TestFunctionProblem(TestFunction function, int dimension)
    : Problem(Info(function).name, Box(function, dimension)), function_(function) {
  set_known_optimum(std::vector<double>(dimension, Info(function).optimum_coordinate), 0.0);
}

double TestFunctionProblem::Evaluate(std::span<const double> x) const {
  switch (function_) {
    case TestFunction::kSphere:
      return CostOf<TestFunction::kSphere>(x);
    case TestFunction::kRastrigin:
      return CostOf<TestFunction::kRastrigin>(x);
    case TestFunction::kRosenbrock:
      return CostOf<TestFunction::kRosenbrock>(x);
    case TestFunction::kAckley:
      return CostOf<TestFunction::kAckley>(x);
  }
  return 0.0;
}

void TestFunctionProblem::EvaluateColumns(const Eigen::Ref<const Eigen::MatrixXd>& population,
                                          Eigen::Index begin, Eigen::Index end,
                                          double* values) const {
  switch (function_) {
    case TestFunction::kSphere:
      return CostOfColumns<TestFunction::kSphere>(population, begin, end, values);
    case TestFunction::kRastrigin:
      return CostOfColumns<TestFunction::kRastrigin>(population, begin, end, values);
    case TestFunction::kRosenbrock:
      return CostOfColumns<TestFunction::kRosenbrock>(population, begin, end, values);
    case TestFunction::kAckley:
      return CostOfColumns<TestFunction::kAckley>(population, begin, end, values);
  }
}

std::vector<ProblemParameter> TestFunctionProblem::Describe() const {
  const auto& info = Info(function_);
  return {{"dimension", std::to_string(dimension()), "-", "number of variables"},
          {"box", fmt::format("[{}, {}]", info.lower, info.upper), "-", "bounds on every axis"}};
}

void RegisterTestFunctions(ProblemRegistry& registry) {
  for (const auto& info : kFunctions) {
    const TestFunction function = info.function;
    registry.Add(MakeEntry<Problem, TestFunctionOptions>(
        info.name, info.description, [function](const TestFunctionOptions& options) {
          return std::make_unique<TestFunctionProblem>(function, options.dimension);
        }));
  }
}

}  // namespace trajbench
