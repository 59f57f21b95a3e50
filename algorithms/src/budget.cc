#include "trajbench/algorithms/budget.h"

#include <fmt/format.h>

#include "trajbench/core/error.h"

namespace trajbench {

std::optional<std::int64_t> NaturalEvaluations(const Algorithm& algorithm, int dimension) {
  return algorithm.EvaluationsPerRun(dimension);
}

std::int64_t DecideBudget(const Algorithm& algorithm, int dimension,
                          std::optional<std::int64_t> requested, const std::string& label) {
  if (requested) {
    if (*requested < 1)
      throw InputError(fmt::format("{}: budget = {}: must be >= 1", label, *requested));
    return *requested;
  }
  if (const auto natural = NaturalEvaluations(algorithm, dimension)) return *natural;
  throw InputError(
      fmt::format("{}: '{}' runs until its budget is spent and has no evaluation count of its own; "
                  "give a budget",
                  label, algorithm.name()));
}

}  // namespace trajbench
