#pragma once

#include <array>
#include <chrono>

#include "trajbench/problems/cell_grid.h"

namespace trajbench {

// Certified lower bounds on the length of any path, with any number of segments, from `start`
// to `end` through X, the set of points all of whose closed cells are cells of `grid` (cells
// outside the grid's box count as missing). Every segment a 3D grid task accepts
// (SegmentInside) lies in X, so a feasible trajectory is such a path, and its cost
// F = sum_i N(v_{i+1} - v_i) with N(d) = ||d||_inf + epsilon ||d||_2 (eq. (3)) is its
// L_inf-length plus epsilon times its L_2-length. Hence, for any feasible trajectory,
//   F >= ChebyshevPathBound(...) + epsilon * EuclideanPathBound(...)
// (each bound below holds for every path in X, the optimum's included). The two lengths are
// bounded apart, so the sum can lose where the shortest L_inf and L_2 paths differ; on delta3d
// both follow the same corner of the obstacle's image.
//
// Both are hop counts over a graph of cells. Real coordinates throughout; start and end must
// lie in X for a path to exist (otherwise the bound may be +inf, which is then right).
//
// ChebyshevPathBound: the cells are sub-cells of side s_j = Delta_j / subdivision (each grid
// cell split in subdivision^3), a sub-cell present when its grid cell is; h = min_j s_j.
// Cut a path of L_inf-length L at L_inf-arclengths 0, h, 2h, ..., mh (m = floor(L / h)): the
// points x_0 = start, x_1, ..., x_m, each in X, and |x_{i+1} - x_i|_inf <= h. Take c_0 any
// sub-cell holding the start. Given a sub-cell c_i holding x_i, the box x_i + [-h, h]^3 lies
// in the 27 sub-cells whose index differs from c_i's by at most 1 per axis (s_j >= h), so one
// of them holds x_{i+1}, and it is present because x_{i+1} is in X (every closed cell holding
// it is present). So c_0, ..., c_m is a walk of king moves (index offsets in {-1, 0, 1}^3)
// over present sub-cells, and D(c_m) <= m, where D is the breadth-first distance from the
// sub-cells holding the start. The rest of the path, of L_inf-length L - mh < h, reaches the
// end, so dist_inf(end, c_m) <= L - mh <= h, and
//   L >= h D(c_m) + dist_inf(end, c_m) >= min { h D(c) + dist_inf(end, c) : dist_inf(end, c) <= h
//   }.
// That minimum is the bound (+inf when no such sub-cell is reached: no path exists). It is
// tight to about h: a king walk over present cells is itself nearly a path. Computed
// breadth-first with bit sets (one bit per sub-cell, a row of x in 64-bit words). Cut by the
// deadline after layer d, every target not reached yet has D >= d + 1, so min(best so far,
// h (d + 1)) is returned, still a bound.
//
// EuclideanPathBound: the cells are sub-cells of side r = Delta / subdivision, present when
// their grid cell is; the grid's resolution Delta must be the same on every axis (else the
// bound returned is ||end - start||_2). Cut a path of L_2-length L at L_2-arclengths 0, R,
// ..., mR (R = hop, m = floor(L / R)): |x_{i+1} - x_i|_2 <= R, so any sub-cell holding x_{i+1}
// is within box distance R (the least L_2 distance between points of the two) of any sub-cell
// holding x_i, and the sub-cells holding a point of X are present (each lies in a grid cell
// holding it). So D(c_m) <= m for the breadth-first distance D over present sub-cells, one hop
// joining sub-cells at box distance <= R, from those holding the start; and as above
//   L >= min { R D(c) + dist_2(end, c) : dist_2(end, c) <= R }.
// Box distance between cells with index offset delta is r ||(|delta| - 1)_+||_2, which is r
// times the least Euclidean distance from delta to {-1, 0, 1}^3: a layer is the present cells
// not reached yet whose exact squared Euclidean distance transform (integer arithmetic, the
// lower envelope of Felzenszwalb and Huttenlocher with exact rational breakpoints) from the
// king-dilated last layer is <= (R / r)^2. A hop may leap over a blocked region thinner than
// R, and it may reach up to about a cell diagonal beyond R, so the bound loses with both too
// large and too small R; each R gives a valid bound, and the best of several is taken by the
// caller. Cut by the deadline after layer d: min(best so far, R (d + 1)), still a bound.
//
// threads: OpenMP threads for the passes over the grid (the result does not depend on it).
using GeodesicClock = std::chrono::steady_clock;

double ChebyshevPathBound(const CellGrid<3>& grid, const std::array<double, 3>& start,
                          const std::array<double, 3>& end, int subdivision,
                          GeodesicClock::time_point deadline, int threads = 1);

double EuclideanPathBound(const CellGrid<3>& grid, const std::array<double, 3>& start,
                          const std::array<double, 3>& end, double hop, int subdivision,
                          GeodesicClock::time_point deadline, int threads = 1);

}  // namespace trajbench
