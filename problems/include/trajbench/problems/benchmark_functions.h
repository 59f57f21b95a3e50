#pragma once

#include <memory>
#include <string>

#include "trajbench/core/problem.h"
#include "trajbench/core/registry.h"

namespace trajbench {

// Classic test functions, all minimised, for algorithm tests and sanity checks.
enum class TestFunction { kSphere, kRastrigin, kRosenbrock, kAckley };

struct TestFunctionOptions {
  int dimension = 6;  // number of variables

  void Bind(OptionList& list) {
    list.Add("dimension", &dimension, "number of variables", Rule::Between(1, 10000));
  }
};

// Sphere      sum x_i^2                                   on [-5.12, 5.12]^d, f(0) = 0
// Rastrigin   10 d + sum (x_i^2 - 10 cos(2 pi x_i))       on [-5.12, 5.12]^d, f(0) = 0
// Rosenbrock  sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2   on [-5, 10]^d,      f(1) = 0
// Ackley      -20 exp(-0.2 sqrt(mean x_i^2))
//             - exp(mean cos(2 pi x_i)) + 20 + e          on [-32.768, 32.768]^d, f(0) = 0
class TestFunctionProblem final : public Problem {
 public:
  TestFunctionProblem(TestFunction function, int dimension);
  double Evaluate(std::span<const double> x) const override;
  std::vector<ProblemParameter> Describe() const override;

 protected:
  // The batch loop with the cost inlined: these costs are a few instructions, as cheap as a
  // virtual call per point.
  void EvaluateColumns(const Eigen::Ref<const Eigen::MatrixXd>& population, Eigen::Index begin,
                       Eigen::Index end, double* values) const override;

 private:
  TestFunction function_;
};

void RegisterTestFunctions(ProblemRegistry& registry);

}  // namespace trajbench
