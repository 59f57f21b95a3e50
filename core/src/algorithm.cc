#include "trajbench/core/algorithm.h"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <exception>

#include "trajbench/core/detail/enum_names.h"
#include "trajbench/core/error.h"

namespace trajbench {
namespace {

constexpr auto kTerminationNames = detail::EnumNames<Termination>(
    "budget_exhausted", "iteration_limit", "converged", "stopped", "failed");

}  // namespace

std::string_view ToString(Termination termination) { return kTerminationNames.NameOf(termination); }

Termination TerminationFromString(std::string_view text) {
  if (const auto termination = kTerminationNames.ValueOf(text)) return *termination;
  throw InputError(
      fmt::format("unknown termination '{}'; valid: {}", text, kTerminationNames.NameList()));
}

RunResult Algorithm::Run(const Problem& problem, const RunSettings& settings, Rng& rng) {
  if (settings.budget < 1) {
    throw InputError(fmt::format("budget = {}: must be >= 1", settings.budget));
  }
  if (settings.threads < 1) {
    throw InputError(fmt::format("threads = {}: must be >= 1", settings.threads));
  }
  Evaluator evaluator(problem, settings.budget, settings.threads, settings.observer, settings.stop);
  SearchContext context{evaluator, problem.bounds(), rng};
  RunResult result;
  const auto start = std::chrono::steady_clock::now();
  try {
    result.termination = Search(context);
  } catch (const BudgetExhausted&) {
    result.termination = Termination::kBudgetExhausted;
  } catch (const StopRequested&) {
    result.termination = Termination::kStopped;
  } catch (const std::exception& error) {
    result.termination = Termination::kFailed;
    // A failed record always says why (results/FORMAT.md): an empty what() is no reason.
    result.message =
        *error.what() ? error.what() : "the algorithm threw an exception with no message";
  } catch (...) {  // `throw 42`: still this trial's failure, not the end of the run
    result.termination = Termination::kFailed;
    result.message = "the algorithm threw an exception that is not a std::exception";
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.evaluations = evaluator.used();
  result.best_point = evaluator.best_point();
  result.best_value = evaluator.best_value();
  result.trace = evaluator.trace();
  // A run stopped from outside before its first evaluation stays stopped: an interrupted
  // trial is never a result (the harness drops it, and --resume runs it again).
  if (!evaluator.has_best() && result.termination != Termination::kFailed &&
      result.termination != Termination::kStopped) {
    result.termination = Termination::kFailed;
    result.message = "the algorithm evaluated no point";
  }
  return result;
}

Termination IterativeAlgorithm::Search(SearchContext& context) {
  Initialize(context);
  for (std::int64_t iteration = 0; iteration < max_iterations_; ++iteration) {
    if (!Step(context, iteration)) return Termination::kConverged;
  }
  return Termination::kIterationLimit;
}

}  // namespace trajbench
