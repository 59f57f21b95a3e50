#pragma once

#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/reference/bracket.h"

namespace trajbench {

// What the 2D solver aims for; the defaults certify delta2d and maze2d
// within 5e-5 (docs/references.md).
struct Reference2dSettings {
  double target_gap = 5e-5;  // stop refining once (UB - LB) / UB is at most this
  double margin = 1e-6;      // grid units: how far UB vertices are pulled off blocked corners
  int first_box_cells = 8;   // side of the first boxes of the lower bound's partition, cells
  int max_boxes = 400000;    // the refinement stops (not certified) past this many boxes
};

// Brackets the optimum F'* of a 2D grid trajectory task: LB <= F'* <= UB.
// UB: a real trajectory (a hop-limited DP over the visibility graph of the blocked set's convex
// corners, polished by a compass search on F' itself), so UB = Evaluate(x) and IsFeasible(x).
// LB = max(N(end - start), the unconstrained shortest path L*, the last completed box branch
// and bound's DP), capped at UB. The proof of each bound is written out in docs/references.md
// ("2D: SolveReference2d").
//
// `certified` is true when the gap reached settings.target_gap within the time limit (or the
// task is proven infeasible); otherwise the bracket holds the bounds reached so far (still
// valid bounds, but not the target precision).
ReferenceBracket SolveReference2d(const GridTrajectoryProblem<2>& problem,
                                  const ReferenceOptions& options,
                                  const Reference2dSettings& settings = {});

}  // namespace trajbench
