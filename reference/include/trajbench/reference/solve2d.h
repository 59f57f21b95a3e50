#pragma once

#include "trajbench/problems/trajectory_problem.h"
#include "trajbench/reference/bracket.h"

namespace trajbench {

// What the 2D solver aims for; the defaults meet issue #10's gaps on delta2d and maze2d.
struct Reference2dSettings {
  double target_gap = 5e-5;  // stop refining once (UB - LB) / UB is at most this
  double margin = 1e-6;      // grid units: how far UB vertices are pulled off blocked corners
  int first_box_cells = 8;   // side of the first boxes of the lower bound's partition, cells
  int max_boxes = 400000;    // the refinement stops (not certified) past this many boxes
};

// Brackets the optimum F'* of a 2D grid trajectory task: LB <= F'* <= UB.
//
// Notation. Work in grid coordinates u (eq. (4)); a cell is the closed unit square
// [i, i + 1] x [j, j + 1]; "blocked" = not a workspace member (every cell outside the grid is
// blocked). A segment is feasible iff no closed blocked cell meets it (the task's SegmentInside),
// so the feasible set is open. The cost of a segment is N(d) = max_j |d_j| + epsilon * |d|_2
// with d in real units (d_j = Delta_j * du_j): a norm, strictly convex because epsilon > 0.
// A trajectory is feasible iff all of its n + 1 segments are; F' = F there (eq. (6)).
//
// Upper bound (a real trajectory). Visibility graph over the start, the end and the convex
// corners of the blocked set, each pulled off its corner by `margin` into the free cell
// diagonal to a blocked one; an edge exists iff the task's own SegmentInside accepts it.
// A hop-limited dynamic programme (d_j[v] = min_u d_{j-1}[u] + N(v - u), j <= n + 1) gives
// the best corner path of at most n + 1 segments; missing vertices are put on a segment.
// Then a compass search polishes the n vertices on F' itself (the task's Evaluate), so every
// accepted step keeps the trajectory feasible; the lower bound's refinement below also offers
// its best chain of box centres to the same polish. UB = Evaluate(x), and IsFeasible(x) holds.
//
// Lower bound 1 (the unconstrained relaxation). Every feasible polyline lies in the closure
// of the free set, a closed polygonal domain. Among all paths in it (any number of segments)
// a shortest one exists and bends only at convex corners of the blocked set: a bend in the
// interior, or on the inside of an edge, can be cut short (strict triangle inequality of N,
// which is strictly convex), and a bend at a reflex corner cannot be taut. Dijkstra over the
// exact corners (plus start and end), with an edge wherever the segment misses the interior of
// the blocked set, finds its length L*. Fewer constraints can only lower the optimum, so
// L* <= F'* (and L* = +inf proves that no feasible trajectory exists). It is the n-vertex
// optimum when the shortest path has at most n + 1 segments.
//
// Lower bound 2 (branch and bound over boxes, when the link limit binds). Partition the
// region of free cells into closed square boxes. For a trajectory with vertex v_i in box B_i
// (v_0 = start, v_{n+1} = end: boxes of radius 0):
//  (a) N(v_{i+1} - v_i) >= w(B_i, B_{i+1}) = min of N over the box of differences
//      B_{i+1} - B_i, attained at the clamp of 0 into it (N grows with each |d_j|).
//  (b) For a in A and b in B, the point of [a, b] at parameter t is within max(r_A, r_B)
//      (Chebyshev, grid units; r = half the box side) of the point at t of the centres'
//      segment [c_A, c_B]. So if [c_A, c_B] meets a point p whose Chebyshev ball of radius
//      r = max(r_A, r_B) lies in the blocked set, every segment from A to B meets a blocked
//      cell and the pair is forbidden. Such p are found cell by cell along [c_A, c_B]: a
//      blocked cell C whose neighbours up to Chebyshev distance k(C) are all blocked gives
//      every p of C expanded by k(C) - r (shrunk when negative).
//  The minimum over chains start, B_1, ..., B_n, end of permitted pairs of sum w is then
//  <= F' of every feasible trajectory: a hop-limited DP (forward values f_i, backward b_i).
//  A box whose f_i + b_i exceeds UB for every i holds no vertex of a trajectory better than
//  the UB and is dropped; a pair is skipped when f_{i-1}(A) + w + b_i(B) > UB, b_i taken
//  from the parent box (a lower bound too, since a child's trajectories are its parent's).
//  Kept boxes are split in four and the DP repeats; each completed DP is a valid LB.
// LB = max(N(end - start), L*, the last completed box DP), capped at UB.
//
// `certified` is true when the gap reached settings.target_gap within the time limit (or the
// task is proven infeasible); otherwise the bracket holds the bounds reached so far (still
// valid bounds, but not the target precision).
ReferenceBracket SolveReference2d(const GridTrajectoryProblem<2>& problem,
                                  const ReferenceOptions& options,
                                  const Reference2dSettings& settings = {});

}  // namespace trajbench
