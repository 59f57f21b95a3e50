#pragma once

#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/reference/bracket.h"

namespace trajbench {

// Brackets the optimum of any trajectory task: 2D grids go to SolveReference2d (solve2d.h),
// 3D grids to SolveReference3d (solve3d.h) where this build has it. Throws InputError for a
// task of another kind, or a 3D task in a build without the 3D solver.
ReferenceBracket SolveReference(const TrajectoryProblem& problem, const ReferenceOptions& options);

// Whether this build brackets tasks of `dimension` (2 or 3) dimensions.
bool ReferenceAvailable(int dimension);

}  // namespace trajbench
