#include "trajbench/reference/solve.h"

#include <fmt/format.h>

#include "trajbench/core/error.h"
#include "trajbench/reference/solve2d.h"
#include "trajbench/reference/solve3d.h"

namespace trajbench {

bool ReferenceAvailable(int dimension) {
  return dimension == 2 || dimension == 3;
}

ReferenceBracket SolveReference(const TrajectoryProblem& problem, const ReferenceOptions& options) {
  if (options.time_limit_seconds <= 0.0 || !(options.time_limit_seconds < 1e9)) {
    throw InputError(
        fmt::format("reference time limit = {} s: must be positive", options.time_limit_seconds));
  }
  if (options.threads < 1) {
    throw InputError(fmt::format("reference threads = {}: must be >= 1", options.threads));
  }
  if (const auto* grid2 = dynamic_cast<const GridTrajectoryProblem<2>*>(&problem)) {
    return SolveReference2d(*grid2, options);
  }
  if (const auto* grid3 = dynamic_cast<const GridTrajectoryProblem<3>*>(&problem)) {
    return SolveReference3d(*grid3, options);
  }
  throw InputError(
      fmt::format("{}: not a grid trajectory task of 2 or 3 dimensions", problem.name()));
}

}  // namespace trajbench
