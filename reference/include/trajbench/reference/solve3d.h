#pragma once

#include <functional>
#include <string>
#include <vector>

#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/reference/bracket.h"

namespace trajbench {

// What the 3D solver aims for; the defaults certify delta3d within 2e-2
// (docs/references.md).
struct Reference3dSettings {
  double target_gap = 2e-2;   // certified when (UB - LB) / UB is at most this
  double aim_gap = 0.019;     // the branch and bound's target T = UB (1 - aim_gap)
  double upper_share = 0.35;  // the UB phase stops at this share of the time limit
  int box_budget = 5000;      // boxes per vertex's set the branch and bound aims to stay near
  int max_rounds = 0;         // branch-and-bound rounds at most (0: until the time limit)
  // The geodesic bound (geodesic3d.h): sub-cells per cell side of its Chebyshev walk (0: no
  // geodesic bound), and the number of hop lengths its Euclidean part tries.
  // -1: as fine as keeps the walk's bit set near 6.4e7 sub-cells, 2 at least (delta3d's 180^3
  // grid: 2, maze3d's 100^3: 4), where a walk loses up to one sub-cell side.
  int geodesic_subdivision = -1;
  int euclidean_hops = 24;
  // The Euclidean part sweeps `euclidean_hops` hop lengths over coarse layers, then climbs
  // from the best of them over fine layers of `euclidean_subdivision` sub-cells per cell side
  // (0: as many as keep them near 4e8 sub-cells), `euclidean_fine_hops` hops at most. Each hop
  // can reach a sub-cell diagonal further than its length, so finer layers lose less per hop;
  // memory (7 bytes a sub-cell) and time grow with the cube.
  int euclidean_fine_hops = 6;
  int euclidean_subdivision = 0;
  // The fine climb runs over the L_inf corridor of a trajectory under the UB (geodesic3d.h's
  // ChebyshevCorridor).
  bool corridor = true;
  // Then the trade-off between the two lengths: the L_2-lengths a trajectory under the UB can
  // have, [L_2 bound, (UB - L_inf bound) / epsilon], cut into slices, each with the L_inf walk
  // over the ellipsoid of its longest length: F >= walk + epsilon * (the slice's shortest
  // length) on the slice. `tradeoff_walks` walks at most, each splitting the slice of the
  // lowest bound (0: none).
  int tradeoff_walks = 12;
  // Called once after the branch and bound, when it ran, with its last DP path (the boxes per
  // vertex, each hop's weight and the norm between the boxes' centres): what the LB is made
  // of. Empty: not called.
  std::function<void(const std::string&)> debug;
};

// Brackets the optimum of a 3D grid trajectory task (delta3d): LB <= F'* <= UB, where F'* is
// the infimum of F' over feasible polylines with the task's n free vertices.
// UB: a real trajectory (an (n + 1)-hop DP over boundary cells with lazily tested visibility,
// polished by a pattern search that accepts only feasible, lower moves); UB = Evaluate(x).
// LB: the larger of the geodesic bound (geodesic3d.h) and, while the gap is still above
// settings.target_gap, the box branch and bound, one box set per free vertex. Everything runs
// against options.time_limit_seconds (the UB phase stops at settings.upper_share of it); the
// result is certified when the gap is at most settings.target_gap (or LB = +inf proves the task
// infeasible), otherwise it holds the valid bounds reached so far. The proofs are written out in
// docs/references.md ("3D: the box branch and bound and the time limit").
//
// Throws InputError when the problem's free vertex count is above 8 (the DP's state is per
// vertex) or its grid is empty.
ReferenceBracket SolveReference3d(const GridTrajectoryProblem<3>& problem,
                                  const ReferenceOptions& options,
                                  const Reference3dSettings& settings = {});

}  // namespace trajbench
