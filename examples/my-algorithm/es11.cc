#include "es11.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "trajbench/core/registry.h"  // MakeEntry

namespace my {

void Es11::Initialize(trajbench::SearchContext& context) {
  const int n = context.bounds.dimension();
  parent_.assign(n, 0.0);
  child_.assign(n, 0.0);
  if (!context.start_point.empty()) {  // the best of a previous stage (staged refinement)
    std::copy(context.start_point.begin(), context.start_point.end(), parent_.begin());
    sigma_ = options_.sigma;
    parent_value_ = context.evaluator.Evaluate(parent_);  // throws BudgetExhausted at the end
  } else {
    Restart(context);
  }
}

void Es11::Restart(trajbench::SearchContext& context) {
  const auto& box = context.bounds;
  for (std::size_t i = 0; i < parent_.size(); ++i) {
    parent_[i] = context.rng.Uniform(box.lower[i], box.upper[i]);
  }
  sigma_ = options_.sigma;
  parent_value_ = context.evaluator.Evaluate(parent_);
}

bool Es11::Step(trajbench::SearchContext& context, std::int64_t /*iteration*/) {
  const auto& box = context.bounds;
  for (std::size_t i = 0; i < parent_.size(); ++i) {
    const double range = box.upper[i] - box.lower[i];
    child_[i] =
        std::clamp(parent_[i] + sigma_ * range * context.rng.Normal(), box.lower[i], box.upper[i]);
  }
  const double value = context.evaluator.Evaluate(child_);
  if (value <= parent_value_) {
    std::swap(parent_, child_);
    parent_value_ = value;
    sigma_ = std::min(sigma_ * options_.success, 1.0);
  } else {
    sigma_ *= std::pow(options_.success, -0.25);  // one success in five keeps sigma level
  }
  if (sigma_ < options_.min_sigma) Restart(context);  // converged here: look elsewhere
  return true;
}

void RegisterMyAlgorithms(trajbench::Registries& registries) {
  registries.algorithms.Add(trajbench::MakeEntry<trajbench::Algorithm, Es11Options>(
      "es11", "(1+1)-ES with the 1/5 success rule, restarted when its step collapses",
      [](const Es11Options& options) { return std::make_unique<Es11>(options); }));
}

}  // namespace my
