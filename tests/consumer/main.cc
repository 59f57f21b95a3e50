// Out-of-tree extension: a new problem and a new algorithm, registered beside the built-ins.
#include <cstdio>
#include <memory>

#include "trajbench/harness/runner.h"
#include "trajbench/harness/registries.h"

namespace {

struct ShiftOptions {
  double shift = 1.5;
  void Bind(trajbench::OptionList& list) { list.Add("shift", &shift, "where the optimum is"); }
};

class ShiftedSphere : public trajbench::Problem {
 public:
  explicit ShiftedSphere(double shift) : Problem("shifted", {{-5, -5}, {5, 5}}), shift_(shift) {}
  double Evaluate(std::span<const double> x) const override {
    return (x[0] - shift_) * (x[0] - shift_) + (x[1] - shift_) * (x[1] - shift_);
  }

 private:
  double shift_;
};

struct NoOptions {
  void Bind(trajbench::OptionList&) {}
};

// Evaluates the centre of the box, then stops.
class Centre : public trajbench::Algorithm {
 public:
  std::string_view name() const override { return "centre"; }

 protected:
  trajbench::Termination Search(trajbench::SearchContext& context) override {
    std::vector<double> x(context.bounds.dimension());
    for (std::size_t i = 0; i < x.size(); ++i)
      x[i] = 0.5 * (context.bounds.lower[i] + context.bounds.upper[i]);
    context.evaluator.Evaluate(x);
    return trajbench::Termination::kIterationLimit;
  }
};

}  // namespace

int main() {
  trajbench::Registries registries;
  registries.problems.Add(trajbench::MakeEntry<trajbench::Problem, ShiftOptions>(
      "shifted", "sphere shifted away from the origin",
      [](const ShiftOptions& o) { return std::make_unique<ShiftedSphere>(o.shift); }));
  registries.algorithms.Add(trajbench::MakeEntry<trajbench::Algorithm, NoOptions>(
      "centre", "evaluates the centre", [](const NoOptions&) { return std::make_unique<Centre>(); }));
  trajbench::ExperimentSpec spec;
  spec.problems = {{"shifted", "", {{"shift", 2.0}}}};
  spec.algorithms = {{"centre"}};
  const auto records = trajbench::RunExperiment(spec, registries);
  std::printf("best %.3f after %lld evaluations\n", records.at(0).result.best_value,
              static_cast<long long>(records.at(0).result.evaluations));
  return records.at(0).result.best_value == 8.0 ? 0 : 1;
}
