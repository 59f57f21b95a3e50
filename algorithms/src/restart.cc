#include "trajbench/algorithms/restart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "trajbench/algorithms/planning.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

// A planner's path as found is the wrapped run's when it was not restarted (a planner spends
// its whole budget, so it is not): the trial's record keeps both answers under a suite's
// restart policy.
class Restarting final : public Algorithm, public PathPlanner {
 public:
  Restarting(RestartFactory make, const RestartOptions& options)
      : make_(std::move(make)), options_(options), first_(make_(0, -1)) {
    if (!first_) throw std::invalid_argument("MakeRestarting: the factory built no algorithm");
    name_ = fmt::format("restart({})", first_->name());
  }

  std::string_view name() const override { return name_; }

  // The first run is the wrapped algorithm's own: its checks are the wrapper's.
  void Validate(const Problem& problem) const override { first_->Validate(problem); }
  void ValidateBudget(const Problem& problem, std::int64_t budget) const override {
    first_->ValidateBudget(problem, budget);
  }

  int restarts() const { return restarts_; }
  std::optional<PlannedPath> planned_path() const override {
    if (restarts_ > 0) return std::nullopt;
    return PlannedPathOf(*first_);
  }

 protected:
  Termination Search(SearchContext& context) override {
    Evaluator& evaluator = context.evaluator;
    restarts_ = 0;
    Termination termination = RunOnce(*first_, context);
    // Independent restarts after a run that ended on its own terms (a tolerance, its own
    // iteration count): the full box, no start point, a fresh stream.
    const auto ended_early = [&](Termination t) {
      return (t == Termination::kConverged || t == Termination::kIterationLimit) &&
             !evaluator.exhausted();
    };
    while (ended_early(termination)) {
      const std::int64_t before = evaluator.used();
      Rng rng(context.rng.NextU64());
      const auto next = make_(restarts_ + 1, evaluator.remaining());
      SearchContext fresh{evaluator, context.bounds, rng};
      ++restarts_;
      termination = RunOnce(*next, fresh);
      // A run that evaluates nothing would repeat forever: end with its own reason.
      if (evaluator.used() == before) {
        --restarts_;
        return termination;
      }
    }
    if (termination == Termination::kBudgetExhausted || evaluator.exhausted())
      throw BudgetExhausted{};
    return termination;
  }

 private:
  // One run; the budget's end is a termination, not an exception, so that the loop decides.
  static Termination RunOnce(Algorithm& algorithm, SearchContext& context) {
    try {
      return algorithm.Minimize(context);
    } catch (const BudgetExhausted&) {
      return Termination::kBudgetExhausted;
    }
  }

  RestartFactory make_;
  RestartOptions options_;
  std::unique_ptr<Algorithm> first_;
  std::string name_;
  int restarts_ = 0;
};

}  // namespace

void RestartOptions::Validate() const { ValidateOptions("restart", *this); }

RestartOptions RestartOptionsFromJson(const nlohmann::json& options) {
  return OptionsFromJson<RestartOptions>("restart", options);
}

nlohmann::json ToJson(const RestartOptions& options) {
  return {{"population_factor", options.population_factor}};
}

std::int64_t RestartPopulation(std::int64_t population, double factor, int restart,
                               std::int64_t cap) {
  const double grown = std::floor(static_cast<double>(population) * std::pow(factor, restart));
  return grown >= static_cast<double>(cap) ? cap : static_cast<std::int64_t>(grown);
}

std::optional<int> RestartsOf(const Algorithm& algorithm) {
  if (const auto* restarting = dynamic_cast<const Restarting*>(&algorithm)) {
    return restarting->restarts();
  }
  return std::nullopt;
}

std::unique_ptr<Algorithm> MakeRestarting(RestartFactory make, const RestartOptions& options) {
  if (!make) throw std::invalid_argument("MakeRestarting: no factory");
  options.Validate();
  return std::make_unique<Restarting>(std::move(make), options);
}

}  // namespace trajbench
