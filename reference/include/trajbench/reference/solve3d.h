#pragma once

#include <functional>
#include <string>
#include <vector>

#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/reference/bracket.h"

namespace trajbench {

// What the 3D solver aims for; the defaults are issue #10's target on delta3d.
struct Reference3dSettings {
  double target_gap = 2e-2;   // certified when (UB - LB) / UB is at most this
  double aim_gap = 0.019;     // the branch and bound's target T = UB (1 - aim_gap)
  double upper_share = 0.35;  // the UB phase stops at this share of the time limit
  int box_budget = 5000;      // boxes per vertex's set the branch and bound aims to stay near
  int max_rounds = 0;         // branch-and-bound rounds at most (0: until the time limit)
  // The geodesic bound (geodesic3d.h): sub-cells per cell side of its Chebyshev walk (0: no
  // geodesic bound), and the number of hop lengths its Euclidean part tries.
  int geodesic_subdivision = 2;
  int euclidean_hops = 24;
  // Called once after the branch and bound, when it ran, with its last DP path (the boxes per
  // vertex, each hop's weight and the norm between the boxes' centres): what the LB is made
  // of. Empty: not called.
  std::function<void(const std::string&)> debug;
  // A feasible trajectory to start from (n * 3 coordinates), e.g. a trial's best point; the
  // UB is at most its value and it is polished too. Empty: none.
  std::vector<double> initial_x;
};

// Brackets the optimum of a 3D grid trajectory task (delta3d): LB <= F'* <= UB, where F'* is
// the infimum of F' over feasible polylines with the task's n free vertices. Notation: the
// cost norm N(d) = max_j |d_j| + epsilon * ||d||_2 (eq. (3)), in real coordinates; a segment is
// feasible when every closed cell it touches is a workspace cell (SegmentInside); F' = F for a
// feasible trajectory. Cells outside the workspace grid are blocked.
//
// Upper bound (a real trajectory). Candidate points at the centres of workspace cells on the
// boundary of the blocked set (one per bucket of a few cells, plus a sparser lattice of free
// cells) and an (n + 1)-hop dynamic programme d_j[v] = min_u d_{j-1}[u] + N(v - u) over
// visible pairs (SegmentInside, tested lazily: only a pair that would improve d_j[v], u taken
// in increasing d_{j-1}[u], and remembered), a vertex allowed to stay (the cost is additive
// along a straight line, so a vertex may sit on a segment). The best
// few DP paths are polished by a pattern search over the 3n coordinates (coordinate steps and
// seeded random directions, step halved when nothing improves) that accepts a move only when
// the task's own Evaluate finds it feasible and lower. x is the best polished vector; UB is
// Evaluate(x), and x is feasible by IsFeasible.
//
// Lower bound (a proof), in two steps; each gives a valid bound and the larger stands.
// First, the geodesic bound (geodesic3d.h, where its argument is written): a feasible
// trajectory is a path through X (below) from start to end, and F is its L_inf-length plus
// epsilon times its L_2-length, so F >= ChebyshevPathBound + epsilon * EuclideanPathBound,
// the second the best over settings.euclidean_hops hop lengths from a third to a fifth of
// ||end - start||_2, times 1 - 1e-9 (a margin for the rounding of the sums; a lower value is
// still a bound). It ignores the limit of n + 1 segments, so it is below the n-vertex optimum
// by what that limit costs; on delta3d it meets the 2e-2 target alone.
// Second, while the gap is still above settings.target_gap, the box branch and bound. Let X
// be the open set of points all of whose closed cells are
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
//  (3) The swept box. Per axis, the point of [a, b] at t lies in S(t) = (1 - t) A + t B, the
//      box [(1 - t) lo_A + t lo_B, (1 - t) hi_A + t hi_B] (tighter than (2): per axis, and
//      shrinking to a point towards the start and end). Every point q of a closed box S
//      lies in a closed cell whose index is, per axis, in [floor(lo), ceil(hi) - 1] (for
//      lo < hi: the cell floor(q_j), or q_j - 1 when q_j = hi is an integer). So when all
//      the cells of that index range are blocked (a count of workspace cells by prefix sums
//      is 0), no point of S(t) is in X and w(A, B) = +inf. The range is taken of S(t) widened
//      by 1e-9 (a larger box only weakens the test; it absorbs the rounding of t), at a few
//      sampled t (any subset of t is sound; the samples only decide how tight it is).
// So F'(x) = sum_i N(v_{i+1} - v_i) >= sum_i w(B_i, B_{i+1}) >= the (n + 1)-hop DP value
// min over box sequences, start -> n boxes -> end (exactly n + 1 hops: without the limit,
// chains of zero-weight edges between touching boxes would leak to the trivial bound).
// Branch and bound, one box set S_i per free vertex i (each starts as the whole partition):
// with a target T < UB, the DP runs capped at T, forwards (f_i[B], B in S_i: the cheapest
// relaxed cost start -> S_1 -> ... -> B) and backwards (g_i[B]: B -> S_{i+1} -> ... -> end).
// Induction: every trajectory cheaper than T has each vertex i in some box of S_i. Then a box
// B of S_i with f_i[B] + g_i[B] >= T holds no vertex i of such a trajectory (its cost is at
// least that sum), so it is dropped from S_i for good, and the invariant holds again. Boxes
// of S_i below T are split into eight (best first, up to settings.box_budget per set) and
// shrunk again; a layer i -> i + 1 pairs S_i with S_{i+1} only, so each vertex's set shrinks
// around where that vertex can still be.
// LB = min(T, DP value) over the boxes left, and never below N(end - start); a round cut by
// the deadline is dropped (the last complete round's value stands).
//
// Time. Everything runs against options.time_limit_seconds: the UB phase (visibility tests,
// DP, polish) stops at settings.upper_share of it and keeps what it has (a pair not tested by
// then counts as invisible, which only removes DP edges), the geodesic bound and then the
// branch and bound take the rest (a geodesic walk cut by the deadline returns the weaker bound
// its completed layers prove; a branch-and-bound round the deadline cuts is dropped). Progress
// is reported at each UB and LB step. The result is certified when the gap is at most
// settings.target_gap (or LB = +inf proves the task infeasible); otherwise it holds the valid
// bounds reached so far, marked not certified.
//
// Throws InputError when the problem's free vertex count is above 8 (the DP's state is per
// vertex) or its grid is empty.
ReferenceBracket SolveReference3d(const GridTrajectoryProblem<3>& problem,
                                  const ReferenceOptions& options,
                                  const Reference3dSettings& settings = {});

}  // namespace trajbench
