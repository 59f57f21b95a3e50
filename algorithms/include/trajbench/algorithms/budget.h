#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "trajbench/core/algorithm.h"

namespace trajbench {

// How a harness decides a trial's budget. An algorithm's natural evaluation count is what one
// run uses on its own in `dimension` variables: H + 2 S W for the GA, H (W + 1) for PSO,
// H + S W for GWO, K times the inner count for a staged wrapper; nothing for algorithms that
// simply run until the budget is spent (random search, the NLopt baselines).
std::optional<std::int64_t> NaturalEvaluations(const Algorithm& algorithm, int dimension);

// The budget of a trial: `requested` when given (it must be >= 1), otherwise the algorithm's
// natural evaluation count. Throws InputError, naming `label`, when there is neither.
std::int64_t DecideBudget(const Algorithm& algorithm, int dimension,
                          std::optional<std::int64_t> requested, const std::string& label);

}  // namespace trajbench
