#pragma once

#include <array>

#include "trajbench/problems/cell_grid.h"
#include "trajbench/reference/clock.h"

namespace trajbench {

// Certified lower bounds on the length of any path, with any number of segments, from `start`
// to `end` through X, the set of points all of whose closed cells are cells of `grid` (cells
// outside the grid's box count as missing). A feasible trajectory of a 3D grid task is such a
// path and its cost is its L_inf-length plus epsilon times its L_2-length, so
//   F >= ChebyshevPathBound(...) + epsilon * EuclideanPathBound(...).
// ChebyshevPathBound: a breadth-first walk of king moves over sub-cells (bit sets);
// EuclideanPathBound: hop layers of length `hop` from an exact integer distance transform (the
// grid's resolution must be the same on every axis). Each returns a valid bound even when the
// deadline cuts it. The proofs are written out in docs/references.md ("3D: the geodesic bound").
//
// threads: OpenMP threads for the passes over the grid (the result does not depend on it).
using GeodesicClock = CpuClock;  // deadlines in CPU time (clock.h)

double ChebyshevPathBound(const CellGrid<3>& grid, const std::array<double, 3>& start,
                          const std::array<double, 3>& end, int subdivision,
                          GeodesicClock::time_point deadline, int threads = 1);

double EuclideanPathBound(const CellGrid<3>& grid, const std::array<double, 3>& start,
                          const std::array<double, 3>& end, double hop, int subdivision,
                          GeodesicClock::time_point deadline, int threads = 1);

// The cells of `grid` that can hold a point of a path from `start` to `end` of L_2-length at
// most `length` (every point p of it has |p - start|_2 + |p - end|_2 <= length: an ellipsoid),
// in a grid cropped to that ellipsoid's bounding box. A path that short lies in these cells, so
// the bounds above computed on them hold for every such path; a cell is kept unless its
// centre is further outside than its diagonal allows.
CellGrid<3> EllipsoidCells(const CellGrid<3>& grid, const std::array<double, 3>& start,
                           const std::array<double, 3>& end, double length);

// The cells of `grid` that can hold a point of a path from `start` to `end` of L_inf-length at
// most `length`, in a grid cropped to their bounding box: a point p of such a path has
// d_inf(start, p) + d_inf(p, end) <= length, and two king walks over sub-cells (from the start
// and from the end, as in ChebyshevPathBound) bound both distances from below for every cell
// holding p. `grid` itself when the deadline cuts the walks.
CellGrid<3> ChebyshevCorridor(const CellGrid<3>& grid, const std::array<double, 3>& start,
                              const std::array<double, 3>& end, double length, int subdivision,
                              GeodesicClock::time_point deadline, int threads = 1);

}  // namespace trajbench
