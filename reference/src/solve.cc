#include "trajbench/reference/solve.h"

#include <fmt/format.h>

#include "trajbench/core/error.h"
#include "trajbench/reference/solve2d.h"

// The 3D solver (issue #10, branch reference3d) plugs in here: set this to 1 and include
// "trajbench/reference/solve3d.h" once reference/src/solve3d.cc is in the build.
#define TRAJBENCH_HAVE_REFERENCE3D 0

namespace trajbench {

bool ReferenceAvailable(int dimension) {
  return dimension == 2 || (dimension == 3 && TRAJBENCH_HAVE_REFERENCE3D);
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
  if (dynamic_cast<const GridTrajectoryProblem<3>*>(&problem)) {
#if TRAJBENCH_HAVE_REFERENCE3D
    return SolveReference3d(*dynamic_cast<const GridTrajectoryProblem<3>*>(&problem), options);
#else
    throw InputError(
        fmt::format("{}: 3D: not available in this build (the 3D reference "
                    "solver is issue #10's other half)",
                    problem.name()));
#endif
  }
  throw InputError(
      fmt::format("{}: not a grid trajectory task of 2 or 3 dimensions", problem.name()));
}

}  // namespace trajbench
