// A (1+1)-evolution strategy with the 1/5 success rule and restarts: the algorithm of
// docs/adding-an-algorithm.md's walkthrough, built out of tree against the installed trajbench.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "trajbench/core/algorithm.h"      // IterativeAlgorithm, SearchContext
#include "trajbench/core/options.h"        // OptionList, Rule
#include "trajbench/harness/registries.h"  // Registries

namespace my {

struct Es11Options {
  double sigma = 0.2;       // first step, as a fraction of each variable's range
  double min_sigma = 1e-9;  // restart from a random point once the step is below this fraction
  double success = 1.5;     // step factor after an improvement (Rechenberg's 1/5 rule)

  void Bind(trajbench::OptionList& list) {
    list.Add("sigma", &sigma, "first step, as a fraction of each variable's range",
             trajbench::Rule::Between(1e-6, 1));
    list.Add("min_sigma", &min_sigma, "restart once the step falls below this fraction",
             trajbench::Rule::Between(1e-15, 1e-2));
    list.Add("success", &success, "step factor after an improvement (failure: its -1/4 power)",
             trajbench::Rule::Between(1.01, 10));
  }
};

class Es11 : public trajbench::IterativeAlgorithm {
 public:
  // No iteration limit of its own: a run ends when the budget is spent.
  explicit Es11(const Es11Options& options)
      : IterativeAlgorithm(/*max_iterations=*/INT64_MAX), options_(options) {}
  std::string_view name() const override { return "es11"; }

 protected:
  void Initialize(trajbench::SearchContext& context) override;
  bool Step(trajbench::SearchContext& context, std::int64_t iteration) override;

 private:
  void Restart(trajbench::SearchContext& context);

  Es11Options options_;
  std::vector<double> parent_, child_;  // sized once per run: no allocation per step
  double parent_value_ = 0;
  double sigma_ = 0;  // fraction of each variable's range
};

// Adds "es11" to `registries`: what the plugin and the user's main both call.
void RegisterMyAlgorithms(trajbench::Registries& registries);

}  // namespace my
