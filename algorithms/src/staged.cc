#include "trajbench/algorithms/staged.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

class StagedRefinement final : public Algorithm {
 public:
  StagedRefinement(std::unique_ptr<Algorithm> inner, const StagedOptions& options)
      : inner_(std::move(inner)),
        options_(options),
        name_(fmt::format("staged({})", inner_->name())) {}

  std::string_view name() const override { return name_; }

  std::optional<std::int64_t> EvaluationsPerRun(int dimension) const override {
    const auto per_stage = inner_->EvaluationsPerRun(dimension);
    if (!per_stage) return {};
    return *per_stage * options_.stages;
  }

  // Each stage runs the wrapped algorithm in the same number of variables.
  void Validate(const Problem& problem) const override { inner_->Validate(problem); }

  // The first stage gets the least: a fixed share (the wrapped algorithm's own count, which
  // needs no check) or the budget / stages, as Search hands it out.
  void ValidateBudget(const Problem& problem, std::int64_t budget) const override {
    if (inner_->EvaluationsPerRun(problem.dimension())) return;
    const std::int64_t first_share = std::max<std::int64_t>(budget / options_.stages, 1);
    try {
      inner_->ValidateBudget(problem, first_share);
    } catch (const InputError& e) {
      throw InputError(fmt::format(
          "{} (staged.stages = {}: the first stage gets budget / stages = {} of the {})", e.what(),
          options_.stages, first_share, budget));
    }
  }

 protected:
  Termination Search(SearchContext& context) override {
    Evaluator& evaluator = context.evaluator;
    const Bounds& full = context.bounds;
    const int dimension = full.dimension();
    // The limit this run was given (the budget, or an outer stage's share), restored after
    // each stage so that wrappers nest.
    const std::int64_t outer_limit = evaluator.used() + evaluator.remaining();
    const auto restore_limit = [&] { evaluator.LimitTo(outer_limit - evaluator.used()); };
    const auto per_stage = inner_->EvaluationsPerRun(dimension);

    Bounds box = full;
    std::vector<double> width(dimension);
    for (int i = 0; i < dimension; ++i) width[i] = full.upper[i] - full.lower[i];
    std::vector<double> start;
    if (!context.start_point.empty()) {
      start.assign(context.start_point.begin(), context.start_point.end());
    }

    Termination termination = Termination::kIterationLimit;
    for (int stage = 0; stage < options_.stages; ++stage) {
      if (stage > 0) {
        // Centred on the best so far, `shrink` times narrower than the last stage's box
        // (before clipping), clipped to the original bounds.
        start = evaluator.best_point();
        for (int i = 0; i < dimension; ++i) {
          width[i] /= options_.shrink;
          box.lower[i] = std::max(full.lower[i], start[i] - 0.5 * width[i]);
          box.upper[i] = std::min(full.upper[i], start[i] + 0.5 * width[i]);
        }
      }
      const std::int64_t left = outer_limit - evaluator.used();
      if (left <= 0) throw BudgetExhausted{};
      const std::int64_t share = per_stage ? *per_stage : left / (options_.stages - stage);
      evaluator.LimitTo(std::max<std::int64_t>(share, 1));
      SearchContext stage_context{evaluator, box, context.rng, start};
      try {
        termination = inner_->Minimize(stage_context);
      } catch (const BudgetExhausted&) {
        termination = Termination::kBudgetExhausted;  // this stage's share, or the whole budget
      } catch (...) {
        restore_limit();
        throw;
      }
      restore_limit();
      if (!evaluator.has_best()) break;  // nothing evaluated: no centre for the next stage
    }
    // A last stage cut off by the budget ends the run as the budget's end, for Run() and for
    // an outer wrapper; any other ending is the last stage's own.
    if (termination == Termination::kBudgetExhausted) throw BudgetExhausted{};
    return termination;
  }

 private:
  std::unique_ptr<Algorithm> inner_;
  StagedOptions options_;
  std::string name_;
};

}  // namespace

void StagedOptions::Validate() const { ValidateOptions("staged", *this); }

StagedOptions StagedOptionsFromJson(const nlohmann::json& options) {
  return OptionsFromJson<StagedOptions>("staged", options);
}

nlohmann::json ToJson(const StagedOptions& options) {
  return {{"stages", options.stages}, {"shrink", options.shrink}};
}

std::unique_ptr<Algorithm> MakeStaged(std::unique_ptr<Algorithm> inner,
                                      const StagedOptions& options) {
  if (!inner) throw std::invalid_argument("MakeStaged: no algorithm to wrap");
  options.Validate();
  return std::make_unique<StagedRefinement>(std::move(inner), options);
}

}  // namespace trajbench
