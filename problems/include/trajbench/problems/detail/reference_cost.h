#pragma once

#include <array>
#include <set>
#include <span>

#include "trajbench/problems/trajectory_problem.h"

namespace trajbench::detail {

// A straightforward implementation of the paper's two stages, kept as the reference that the
// benchmark measures the fast cost against (and that tests compare it with): first collect
// the cell set B of a segment into a std::set, the way the paper's modified Bresenham
// algorithm does (for each axis, every integer plane the segment crosses, the cells around the
// crossing point, plus the cells around both endpoints); then test every cell of B. Where the
// crossing point lies within rounding of another axis' boundary, the crossing times decide its
// side (the slab test's definition of B, which the walk shares), not its rounded coordinate.
// Not for production: it allocates per segment and never stops early.

// B of the segment between two points in grid coordinates.
template <int Dim>
std::set<Cell<Dim>> CollectSegmentCells(const std::array<double, Dim>& from,
                                        const std::array<double, Dim>& to);

// F' of eq. (6) computed that way.
template <int Dim>
double ReferencePenalisedCost(const GridTrajectoryProblem<Dim>& problem, std::span<const double> x);

}  // namespace trajbench::detail
