#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "trajbench/problems/cell_grid.h"
#include "trajbench/problems/trajectory_problem.h"

namespace trajbench {

// Writes the boundary of a 3D cell set as binary STL, in the grid's real coordinates: the faces
// between a member cell and a non-member or out-of-grid neighbour, coplanar ones merged into
// rectangles (greedy meshing; two triangles each, normal outward), so a solid block of cells
// costs 12 triangles whatever its size. The surface is closed (it encloses exactly the member
// cells) but may have T-junctions where rectangles of different sizes meet along an edge.
// Returns the number of triangles. Throws IoError if the file cannot be written.
std::int64_t WriteBoundaryStl(const CellGrid<3>& grid, const std::string& path);

// A cell set as JSON: size, offset k_j and resolution Delta_j (eq. (4): cell i of axis j covers
// [i Delta_j - k_j, (i + 1) Delta_j - k_j]), the member count, and the members as runs
// [first, last) of the linear index i_0 + size_0 (i_1 + size_1 i_2) (axis 0 fastest).
template <int Dim>
nlohmann::json GridToJson(const CellGrid<Dim>& grid);
// Reads GridToJson's output back (for tools and tests).
template <int Dim>
CellGrid<Dim> GridFromJson(const nlohmann::json& json);

// What a tool needs to recompute the cost: the name, coordinates' unit, start, end, n, bounds,
// weights, the problem's parameters and the names of the grid files.
nlohmann::json TaskToJson(const TrajectoryProblem& problem);
// A decision vector's polyline and its evaluation (F', F, per-segment rho, length, cells).
nlohmann::json TrajectoryToJson(const TrajectoryProblem& problem, std::span<const double> x);

struct ExportedFile {
  std::string path;
  std::string description;
};
// Writes into `directory` (created if missing): task.json, one GRID.json per cell set,
// GRID.stl for each 3D one when `stl` (WriteBoundaryStl: tens of MB for delta3d's sets, whose
// JSON holds the same cells in a few MB), and trajectory_K.json for each decision vector
// given. For the delta tasks also C_theta.json (and .stl in 3D): the obstacle's image in joint
// space, built on `threads` threads (listed in task.json's grids; the cost does not use it).
std::vector<ExportedFile> ExportTask(const TrajectoryProblem& problem, const std::string& directory,
                                     const std::vector<std::vector<double>>& trajectories = {},
                                     int threads = 2, bool stl = true);

}  // namespace trajbench
