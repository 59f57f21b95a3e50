#include "trajbench/problems/export.h"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <variant>
#include <vector>

#include "trajbench/core/error.h"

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

// A rectangle of the boundary in grid units: on the plane u[axis] = layer, covering
// [b0, b0 + width] x [c0, c0 + height] on the axes (b, c) = (axis + 1, axis + 2) cyclic, facing
// `sign` along `axis` (out of the cells).
struct BoundaryRectangle {
  int axis, sign, layer, b0, c0, width, height;
};

// The boundary of the cell set as rectangles: greedy meshing. For each axis, direction and
// layer, the faces between a member cell and a non-member (or out-of-grid) neighbour form a 2D
// mask; each rectangle starts at the first face left in scan order (c, then b), grows along b
// while the faces continue, then along c while whole rows of that width continue, and its
// faces are taken out. Coplanar faces merge, so a solid block costs 6 rectangles; the union of
// the rectangles is exactly the set of boundary faces (tests/problems/export_test.cc checks the
// enclosed volume and every cell's inside/outside by ray casting).
std::vector<BoundaryRectangle> BoundaryRectangles(const CellGrid<3>& grid) {
  std::vector<BoundaryRectangle> rectangles;
  const auto size = grid.size();
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    const int nb = size[b], nc = size[c];
    std::vector<char> mask(static_cast<std::size_t>(nb) * nc);
    for (int sign : {-1, 1}) {
      for (int i = 0; i < size[axis]; ++i) {
        bool any = false;
        for (int jc = 0; jc < nc; ++jc) {
          for (int jb = 0; jb < nb; ++jb) {
            Cell<3> cell{};
            cell[axis] = i;
            cell[b] = jb;
            cell[c] = jc;
            Cell<3> neighbour = cell;
            neighbour[axis] += sign;
            const bool face = grid.Contains(cell) && !grid.Contains(neighbour);
            mask[static_cast<std::size_t>(jc) * nb + jb] = face;
            any = any || face;
          }
        }
        if (!any) continue;
        const auto at = [&](int jb, int jc) -> char& {
          return mask[static_cast<std::size_t>(jc) * nb + jb];
        };
        for (int jc = 0; jc < nc; ++jc) {
          for (int jb = 0; jb < nb; ++jb) {
            if (!at(jb, jc)) continue;
            int width = 1;
            while (jb + width < nb && at(jb + width, jc)) ++width;
            int height = 1;
            for (; jc + height < nc; ++height) {
              bool row = true;
              for (int k = 0; k < width && row; ++k) row = at(jb + k, jc + height);
              if (!row) break;
            }
            for (int h = 0; h < height; ++h) {
              for (int k = 0; k < width; ++k) at(jb + k, jc + h) = 0;
            }
            rectangles.push_back({axis, sign, i + (sign > 0 ? 1 : 0), jb, jc, width, height});
          }
        }
      }
    }
  }
  return rectangles;
}

}  // namespace

std::int64_t WriteBoundaryStl(const CellGrid<3>& grid, const std::string& path) {
  const std::vector<BoundaryRectangle> rectangles = BoundaryRectangles(grid);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw IoError("cannot write " + path);
  char header[80] = {};
  std::snprintf(header, sizeof header, "trajbench cell boundary, %zu rectangles",
                rectangles.size());
  out.write(header, 80);
  const std::uint32_t triangles = static_cast<std::uint32_t>(2 * rectangles.size());
  char count[4];
  std::memcpy(count, &triangles, 4);
  out.write(count, 4);
  for (const BoundaryRectangle& r : rectangles) {
    // The four corners in grid units, counter-clockwise seen from outside: e_b x e_c = e_axis.
    const int b = (r.axis + 1) % 3, c = (r.axis + 2) % 3;
    const int kSquare[4][2] = {{0, 0}, {r.width, 0}, {r.width, r.height}, {0, r.height}};
    std::array<std::array<double, 3>, 4> corners{};
    for (int k = 0; k < 4; ++k) {
      const int corner = r.sign > 0 ? k : 3 - k;  // reversed for the -axis face
      std::array<double, 3> u{};
      u[r.axis] = r.layer;
      u[b] = r.b0 + kSquare[corner][0];
      u[c] = r.c0 + kSquare[corner][1];
      for (int j = 0; j < 3; ++j) corners[k][j] = grid.FromGrid(j, u[j]);
    }
    for (const auto& triangle : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      for (int j = 0; j < 3; ++j) WriteFloat(out, j == r.axis ? r.sign : 0.0);
      for (int k : triangle) {
        for (int j = 0; j < 3; ++j) WriteFloat(out, corners[k][j]);
      }
      out.write("\0\0", 2);  // attribute byte count
    }
  }
  if (!out) throw IoError("cannot write " + path);
  return static_cast<std::int64_t>(triangles);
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
  const nlohmann::json parameters = ToJson(problem.Describe());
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
                                     int threads, bool stl) {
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
  // Owned here for as long as `grids` points into them.
  const std::vector<ExportGrid> export_only = problem.ExportOnlyGrids(threads);
  for (const ExportGrid& extra : export_only) {
    const NamedGrid named{
        extra.name, extra.unit, extra.description,
        std::visit([](const auto& grid) -> GridRef { return &grid; }, extra.grid)};
    grids.push_back(named);
    task["grids"].push_back({{"name", named.name},
                             {"unit", named.unit},
                             {"description", named.description},
                             {"file", named.name + ".json"}});
  }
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
            if (!stl) return;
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
