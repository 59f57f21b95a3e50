#include "trajbench/problems/export.h"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <variant>

#include "trajbench/core/error.h"
#include "trajbench/problems/delta_tasks.h"

namespace trajbench {
namespace {

void WriteFloat(std::ofstream& out, double value) {
  const float f = static_cast<float>(value);
  char bytes[4];
  std::memcpy(bytes, &f, 4);  // STL is little-endian, as is every platform trajbench targets
  out.write(bytes, 4);
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text << '\n';
  if (!out) throw IoError("cannot write " + path);
}

// Calls face(cell, axis, sign) for every member cell's face whose neighbour is not a member.
template <typename Face>
void ForEachBoundaryFace(const CellGrid<3>& grid, Face&& face) {
  grid.ForEachMember([&](const Cell<3>& cell) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {-1, 1}) {
        Cell<3> neighbour = cell;
        neighbour[axis] += sign;
        if (!grid.Contains(neighbour)) face(cell, axis, sign);
      }
    }
  });
}

// The obstacle's image in joint space, at the resolution of the task's A_theta: not part of the
// cost, so only exports build it (it takes as long as A_theta). Empty for other tasks.
using AnyGrid = std::variant<std::monostate, CellGrid<2>, CellGrid<3>>;
AnyGrid ObstacleImage(const TrajectoryProblem& problem, int threads) {
  if (const auto* d2 = dynamic_cast<const Delta2dProblem*>(&problem)) {
    return d2->output_workspace().JointSlice(d2->theta1(), d2->workspace().resolution()[0], threads,
                                             JointSet::kObstacleImage);
  }
  if (const auto* d3 = dynamic_cast<const Delta3dProblem*>(&problem)) {
    return d3->output_workspace().JointWorkspace(d3->workspace().resolution()[0], threads,
                                                 JointSet::kObstacleImage);
  }
  return std::monostate{};
}

}  // namespace

std::int64_t WriteBoundaryStl(const CellGrid<3>& grid, const std::string& path) {
  std::int64_t faces = 0;
  ForEachBoundaryFace(grid, [&](const Cell<3>&, int, int) { ++faces; });
  std::ofstream out(path, std::ios::binary);
  if (!out) throw IoError("cannot write " + path);
  char header[80] = {};
  std::snprintf(header, sizeof header, "trajbench cell boundary, %lld faces",
                static_cast<long long>(faces));
  out.write(header, 80);
  const std::uint32_t triangles = static_cast<std::uint32_t>(2 * faces);
  char count[4];
  std::memcpy(count, &triangles, 4);
  out.write(count, 4);
  ForEachBoundaryFace(grid, [&](const Cell<3>& cell, int axis, int sign) {
    // The face's four corners in grid units, counter-clockwise seen from outside: axes
    // (b, c) = (axis + 1, axis + 2) cyclic, so e_b x e_c = e_axis.
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    static constexpr int kSquare[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    std::array<std::array<double, 3>, 4> corners{};
    for (int k = 0; k < 4; ++k) {
      const int corner = sign > 0 ? k : 3 - k;  // reversed for the -axis face
      std::array<double, 3> u{static_cast<double>(cell[0]), static_cast<double>(cell[1]),
                              static_cast<double>(cell[2])};
      u[axis] += sign > 0 ? 1.0 : 0.0;
      u[b] += kSquare[corner][0];
      u[c] += kSquare[corner][1];
      for (int j = 0; j < 3; ++j) corners[k][j] = grid.FromGrid(j, u[j]);
    }
    for (const auto& triangle : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      for (int j = 0; j < 3; ++j) WriteFloat(out, j == axis ? sign : 0.0);
      for (int k : triangle) {
        for (int j = 0; j < 3; ++j) WriteFloat(out, corners[k][j]);
      }
      out.write("\0\0", 2);  // attribute byte count
    }
  });
  if (!out) throw IoError("cannot write " + path);
  return 2 * faces;
}

template <int Dim>
nlohmann::json GridToJson(const CellGrid<Dim>& grid) {
  nlohmann::json runs = nlohmann::json::array();
  std::int64_t run_start = -1, previous = -2;
  grid.ForEachMember([&](const Cell<Dim>& cell) {
    const std::int64_t index = grid.LinearIndex(cell);
    if (index != previous + 1) {
      if (run_start >= 0) runs.push_back({run_start, previous + 1});
      run_start = index;
    }
    previous = index;
  });
  if (run_start >= 0) runs.push_back({run_start, previous + 1});
  return {{"dimension", Dim},
          {"size", grid.size()},
          {"offset", grid.offset()},
          {"resolution", grid.resolution()},
          {"cells", grid.Count()},
          {"index", "i_0 + size_0 * (i_1 + size_1 * i_2), axis 0 fastest"},
          {"cell_span",
           "cell i of axis j covers [i * resolution_j - offset_j, "
           "(i + 1) * resolution_j - offset_j] (eq. (4))"},
          {"runs", runs}};
}

template <int Dim>
CellGrid<Dim> GridFromJson(const nlohmann::json& json) {
  if (json.at("dimension").get<int>() != Dim)
    throw InputError(fmt::format("grid JSON: dimension {} where {} was expected",
                                 json.at("dimension").get<int>(), Dim));
  CellGrid<Dim> grid(json.at("size").get<Cell<Dim>>(),
                     json.at("offset").get<std::array<double, Dim>>(),
                     json.at("resolution").get<std::array<double, Dim>>());
  for (const auto& run : json.at("runs")) {
    for (std::int64_t index = run[0].get<std::int64_t>(); index < run[1].get<std::int64_t>();
         ++index)
      grid.Set(grid.CellAt(index));
  }
  return grid;
}

template nlohmann::json GridToJson<2>(const CellGrid<2>&);
template nlohmann::json GridToJson<3>(const CellGrid<3>&);
template CellGrid<2> GridFromJson<2>(const nlohmann::json&);
template CellGrid<3> GridFromJson<3>(const nlohmann::json&);

nlohmann::json TaskToJson(const TrajectoryProblem& problem) {
  nlohmann::json parameters = nlohmann::json::array();
  for (const auto& p : problem.Describe()) {
    parameters.push_back(
        {{"name", p.name}, {"value", p.value}, {"unit", p.unit}, {"description", p.description}});
  }
  nlohmann::json grids = nlohmann::json::array();
  for (const auto& grid : problem.Grids()) {
    grids.push_back({{"name", grid.name},
                     {"unit", grid.unit},
                     {"description", grid.description},
                     {"file", grid.name + ".json"}});
  }
  const CostWeights& w = problem.weights();
  return {{"problem", problem.name()},
          {"unit", problem.unit()},
          {"space_dimension", problem.space_dimension()},
          {"free_vertices", problem.free_vertices()},
          {"start", problem.start()},
          {"end", problem.end()},
          {"bounds", {{"lower", problem.bounds().lower}, {"upper", problem.bounds().upper}}},
          {"weights", {{"epsilon", w.epsilon}, {"p1", w.p1}, {"p2", w.p2}}},
          {"cost",
           "F' = sum_i rho_i + epsilon |s_i| + [B_i not in workspace] (p1 |s_i| + p2), "
           "B_i = closed cells the segment s_i touches (eqs. (3), (6), (7))"},
          {"workspace_grid", grids.empty() ? "" : grids[0]["file"].get<std::string>()},
          {"grids", grids},
          {"parameters", parameters}};
}

nlohmann::json TrajectoryToJson(const TrajectoryProblem& problem, std::span<const double> x) {
  const TrajectoryReport report = problem.EvaluateDetailed(x);
  nlohmann::json segments = nlohmann::json::array();
  for (const auto& s : report.segments) {
    segments.push_back({{"chebyshev", s.chebyshev},
                        {"euclidean", s.euclidean},
                        {"cells", s.cells},
                        {"inside", s.inside}});
  }
  return {{"problem", problem.name()},
          {"unit", problem.unit()},
          {"x", std::vector<double>(x.begin(), x.end())},
          {"vertices", report.vertices},
          {"penalised_cost", report.penalised_cost},
          {"cost", report.cost},
          {"chebyshev_sum", report.chebyshev_sum},
          {"feasible", report.feasible},
          {"segments", segments}};
}

std::vector<ExportedFile> ExportTask(const TrajectoryProblem& problem, const std::string& directory,
                                     const std::vector<std::vector<double>>& trajectories,
                                     int threads) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory))
    throw IoError(fmt::format("export: cannot create directory '{}': {}", directory,
                              error ? error.message() : "it exists and is not a folder"));
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    if (static_cast<int>(trajectories[k].size()) != problem.dimension()) {
      throw InputError(fmt::format("export: trajectory {} has {} values; {} needs {}", k,
                                   trajectories[k].size(), problem.name(), problem.dimension()));
    }
  }
  std::vector<ExportedFile> files;
  const auto path = [&](const std::string& name) { return (fs::path(directory) / name).string(); };
  std::vector<NamedGrid> grids = problem.Grids();
  nlohmann::json task = TaskToJson(problem);
  const AnyGrid image = ObstacleImage(problem, threads);
  std::visit(
      [&](const auto& grid) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(grid)>, std::monostate>) {
          const NamedGrid named{"C_theta", "deg",
                                "the obstacle's image: drive angles that put the platform in a "
                                "cell of A_P touching C (not in the cost's workspace)",
                                &grid};
          grids.push_back(named);
          task["grids"].push_back({{"name", named.name},
                                   {"unit", named.unit},
                                   {"description", named.description},
                                   {"file", named.name + ".json"}});
        }
      },
      image);
  WriteText(path("task.json"), task.dump(1));
  files.push_back({path("task.json"), "start, end, bounds, weights, parameters"});
  for (const auto& named : grids) {
    std::visit(
        [&](const auto* grid) {
          WriteText(path(named.name + ".json"), GridToJson(*grid).dump());
          files.push_back(
              {path(named.name + ".json"),
               fmt::format("{}: {} cells, {}", named.name, grid->Count(), named.description)});
          if constexpr (std::is_same_v<std::decay_t<decltype(*grid)>, CellGrid<3>>) {
            const auto triangles = WriteBoundaryStl(*grid, path(named.name + ".stl"));
            files.push_back(
                {path(named.name + ".stl"), fmt::format("{}: boundary, {} triangles ({})",
                                                        named.name, triangles, named.unit)});
          }
        },
        named.grid);
  }
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    const std::string name = fmt::format("trajectory_{}.json", k);
    WriteText(path(name), TrajectoryToJson(problem, trajectories[k]).dump(1));
    files.push_back({path(name), "vertices and per-segment evaluation"});
  }
  return files;
}

}  // namespace trajbench
