// A working plugin: an algorithm that samples the box uniformly, registered as "plugin-random".
#include <memory>

#include "trajbench/cli/plugin.h"
#include "trajbench/core/registry.h"

namespace {

struct NoOptions {
  void Bind(trajbench::OptionList&) {}
};

class PluginRandom : public trajbench::Algorithm {
 public:
  std::string_view name() const override { return "plugin-random"; }

 protected:
  trajbench::Termination Search(trajbench::SearchContext& context) override {
    std::vector<double> x(context.bounds.dimension());
    for (;;) {  // until the evaluator throws BudgetExhausted
      for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = context.rng.Uniform(context.bounds.lower[i], context.bounds.upper[i]);
      }
      context.evaluator.Evaluate(x);
    }
  }
};

void Register(trajbench::Registries& registries) {
  registries.algorithms.Add(trajbench::MakeEntry<trajbench::Algorithm, NoOptions>(
      "plugin-random", "uniform sampling, from a plugin",
      [](const NoOptions&) { return std::make_unique<PluginRandom>(); }));
}

}  // namespace

TRAJBENCH_PLUGIN("test-good", Register)
