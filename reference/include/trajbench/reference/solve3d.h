#pragma once

#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/reference/bracket.h"

namespace trajbench {

// Brackets the optimum of a 3D grid trajectory task (delta3d): LB <= F'* <= UB, where F'* is
// the infimum of F' over feasible polylines with the task's n free vertices. Notation: the
// cost norm N(d) = max_j |d_j| + epsilon * ||d||_2 (eq. (3)), in real coordinates; a segment is
// feasible when every closed cell it touches is a workspace cell (SegmentInside); F' = F for a
// feasible trajectory. Cells outside the workspace grid are blocked.
//
// Upper bound (a real trajectory). Candidate points at the centres of workspace cells on the
// boundary of the blocked set (one per bucket of a few cells, plus a sparser lattice of free
// cells), a visibility matrix between them by SegmentInside, and an (n + 1)-hop dynamic
// programme d_j[v] = min_u d_{j-1}[u] + N(v - u) over visible pairs, a vertex allowed to stay
// (the cost is additive along a straight line, so a vertex may sit on a segment). The best
// few DP paths are polished by a pattern search over the 3n coordinates (coordinate steps and
// seeded random directions, step halved when nothing improves) that accepts a move only when
// the task's own Evaluate finds it feasible and lower. x is the best polished vector; UB is
// Evaluate(x), and x is feasible by IsFeasible.
//
// Lower bound (a proof). Let X be the open set of points all of whose closed cells are
// workspace cells: a feasible segment lies in X, and so do its ends. Partition (a superset of)
// X into boxes (in grid coordinates), each box shrunk to the hull of the workspace cells it
// overlaps. Every vertex v_i of a feasible trajectory lies in some box B_i; the start and end
// are their own point boxes. For boxes A, B:
//  (1) N(b - a) >= w(A, B) := N(clamp(0, [lo_B - hi_A, hi_B - lo_A])) for all a in A, b in B:
//      N grows with every |d_j|, and the clamp of 0 into the box of differences minimises
//      every |d_j| at once. (Real units: grid differences times the cell size.)
//  (2) Segments [a, b] with a in A, b in B stay, at parameter t, within Chebyshev distance
//      (1 - t) r_A + t r_B <= R := max(r_A, r_B) (grid units, r = half the box's longest side)
//      of the centres' segment [c_A, c_B] at t. If some point p of the centres' segment has
//      the open box (p - R, p + R) inside the blocked cells, no segment from A to B is
//      feasible (the point of [a, b] at that t lies in that open box, and one of its closed
//      cells with positive overlap is blocked, while a feasible segment touches none): then
//      w(A, B) = +inf. The test walks the centres' segment over the closed cells it touches
//      (TraverseSegment's conservative set): for R <= 1/2 over half cells, a half cell
//      [s/2, (s + 1)/2] whose open R-neighbourhood meets only blocked cells (2 per axis); for
//      R > 1/2 over whole cells, a cell whose blocked Chebyshev clearance is >= ceil(R).
// So F'(x) = sum_i N(v_{i+1} - v_i) >= sum_i w(B_i, B_{i+1}) >= the (n + 1)-hop DP value
// min over box sequences, start -> n boxes -> end (exactly n + 1 hops: without the limit,
// chains of zero-weight edges between touching boxes would leak to the trivial bound).
// Branch and bound: with a target T < UB, the DP runs capped at T, forwards (f_i[B]) and
// backwards (g_k[B]); a box with f_i[B] + g_{n+1-i}[B] >= T for every i holds no vertex of a
// trajectory cheaper than T (the boxes pruned before hold none either, by induction), so it
// is dropped for good; boxes whose value is below T are split into eight and shrunk again.
// LB = min(T, DP value) over the boxes left, and never below N(end - start). It is certified
// when the refinement ends by reaching T or the smallest box size, not by the time limit.
//
// Throws InputError when the problem's free vertex count is above 8 (the DP's state is per
// vertex) or its grid is empty.
ReferenceBracket SolveReference3d(const GridTrajectoryProblem<3>& problem,
                                  const ReferenceOptions& options);

}  // namespace trajbench
