#include "trajbench/problems/export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "trajbench/problems/delta_tasks.h"
#include "trajbench/problems/maze.h"

namespace trajbench {
namespace {

std::filesystem::path TempDirectory(const std::string& name) {
  auto path = std::filesystem::temp_directory_path() /
              ("trajbench_export_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  return path;
}

// delta2d at 2 deg and 20 mm cells: the sets of a delta task, quickly.
std::unique_ptr<Delta2dProblem> CoarseDelta2d() {
  Delta2dOptions options;
  options.resolution = 2;
  options.cell_mm = 20;
  return Delta2dProblem::Create(options);
}

TEST(Export, StlMergesCoplanarFacesIntoRectangles) {
  const auto dir = TempDirectory("stl");
  std::filesystem::create_directories(dir);
  CellGrid<3> grid({4, 4, 4}, {0, 0, 0}, {10, 10, 10});
  grid.Set({1, 1, 1});
  EXPECT_EQ(WriteBoundaryStl(grid, (dir / "one.stl").string()), 12);  // 6 faces
  grid.Set({2, 1, 1});
  // The shared face dropped and the side faces of the two cells merged: still 6 rectangles.
  EXPECT_EQ(WriteBoundaryStl(grid, (dir / "two.stl").string()), 12);
  // A full 4 x 4 x 4 block: its 6 * 16 outer faces are 6 rectangles.
  grid.Fill([](const Cell<3>&) { return true; }, 1);
  EXPECT_EQ(WriteBoundaryStl(grid, (dir / "block.stl").string()), 12);
  EXPECT_EQ(std::filesystem::file_size(dir / "block.stl"), 84u + 50u * 12u);
  // An L of three cells: the -z and +z faces are L-shaped, two rectangles each.
  CellGrid<3> ell({2, 2, 1}, {0, 0, 0}, {1, 1, 1});
  ell.Set({0, 0, 0});
  ell.Set({1, 0, 0});
  ell.Set({0, 1, 0});
  EXPECT_EQ(WriteBoundaryStl(ell, (dir / "ell.stl").string()), 2 * (2 + 2 + 2 + 2 + 2));
  // Coordinates are real (the 10-unit cells), normals outward: check the first triangle.
  CellGrid<3> single({1, 1, 1}, {0, 0, 0}, {10, 10, 10});
  single.Set({0, 0, 0});
  WriteBoundaryStl(single, (dir / "single.stl").string());
  std::ifstream in(dir / "single.stl", std::ios::binary);
  in.seekg(84);
  float values[12];
  in.read(reinterpret_cast<char*>(values), sizeof values);
  const Eigen::Vector3f normal(values[0], values[1], values[2]);
  const Eigen::Vector3f a(values[3], values[4], values[5]), b(values[6], values[7], values[8]),
      c(values[9], values[10], values[11]);
  EXPECT_NEAR(((b - a).cross(c - a)).normalized().dot(normal), 1.0f, 1e-6f);  // counter-clockwise
  EXPECT_NEAR(std::abs(normal.sum()), 1.0f, 1e-6f);
  for (float v : {a.x(), a.y(), a.z(), b.x(), c.z()}) EXPECT_TRUE(v == 0.0f || v == 10.0f);
  std::filesystem::remove_all(dir);
}

struct StlTriangle {
  Eigen::Vector3d normal;
  std::array<Eigen::Vector3d, 3> corners;
};

std::vector<StlTriangle> ReadStl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(80);
  std::uint32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), 4);
  std::vector<StlTriangle> triangles(count);
  for (auto& t : triangles) {
    float values[12];
    in.read(reinterpret_cast<char*>(values), sizeof values);
    t.normal = Eigen::Vector3d(values[0], values[1], values[2]);
    for (int k = 0; k < 3; ++k)
      t.corners[k] = Eigen::Vector3d(values[3 + 3 * k], values[4 + 3 * k], values[5 + 3 * k]);
    in.ignore(2);
  }
  EXPECT_TRUE(in) << path;
  return triangles;
}

// Whether `centre` is inside the closed surface: the parity of the triangles a ray along +x
// crosses. A cell centre can lie on the diagonal shared by a rectangle's two triangles, so the
// ray starts a little off it (far less than a cell) and meets no edge.
bool InsideByRayCasting(const std::vector<StlTriangle>& triangles, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d point = centre + Eigen::Vector3d(0, 1.3e-4, 0.7e-4);
  int crossings = 0;
  for (const auto& t : triangles) {
    if (std::abs(t.normal.x()) != 1.0) continue;  // only faces across x cut a ray along x
    if (t.corners[0].x() <= point.x()) continue;
    // The triangle's (y, z) projection: inside when on one side of all three edges.
    int positive = 0, negative = 0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = t.corners[k];
      const Eigen::Vector3d& b = t.corners[(k + 1) % 3];
      const double cross =
          (b.y() - a.y()) * (point.z() - a.z()) - (b.z() - a.z()) * (point.y() - a.y());
      (cross > 0 ? positive : negative) += 1;
    }
    if (positive == 3 || negative == 3) ++crossings;
  }
  return crossings % 2 == 1;
}

TEST(Export, StlEnclosesExactlyTheMemberCells) {
  // A set with holes, overhangs and cells touching the grid's walls.
  CellGrid<3> grid({7, 6, 5}, {3, -2, 1}, {2, 1, 0.5});
  grid.Fill([](const Cell<3>& c) { return (c[0] * 7 + c[1] * 3 + c[2] * 5) % 4 != 0; }, 1);
  grid.Set({3, 3, 2}, false);  // an enclosed void
  const auto dir = TempDirectory("closed");
  std::filesystem::create_directories(dir);
  const auto path = dir / "set.stl";
  const std::int64_t written = WriteBoundaryStl(grid, path.string());
  const auto triangles = ReadStl(path);
  ASSERT_EQ(static_cast<std::int64_t>(triangles.size()), written);
  // Divergence theorem: the enclosed volume is sum over triangles of (a . (b x c)) / 6; it
  // equals the member count times the cell volume only if the surface is closed and oriented
  // outward. The net area vector of a closed surface is zero.
  double volume = 0;
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (const auto& t : triangles) {
    const auto& [a, b, c] = t.corners;
    volume += a.dot(b.cross(c)) / 6;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    area += n / 2;
    EXPECT_GT(n.dot(t.normal), 0);  // the stated normal matches the winding
  }
  const double cell_volume = 2 * 1 * 0.5;
  EXPECT_NEAR(volume, static_cast<double>(grid.Count()) * cell_volume, 1e-9);
  EXPECT_NEAR(area.norm(), 0, 1e-9);
  // Every cell, member or not, is where the surface says.
  for (std::int64_t i = 0; i < grid.cell_count(); ++i) {
    const Cell<3> cell = grid.CellAt(i);
    const Eigen::Vector3d centre(grid.CellCentre(0, cell[0]), grid.CellCentre(1, cell[1]),
                                 grid.CellCentre(2, cell[2]));
    EXPECT_EQ(InsideByRayCasting(triangles, centre), grid.Contains(cell)) << i;
  }
  // Fewer rectangles than unmerged faces.
  std::int64_t faces = 0;
  grid.ForEachMember([&](const Cell<3>& cell) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {-1, 1}) {
        Cell<3> neighbour = cell;
        neighbour[axis] += sign;
        faces += grid.Contains(neighbour) ? 0 : 1;
      }
    }
  });
  EXPECT_LT(written, 2 * faces);
  std::filesystem::remove_all(dir);
}

TEST(Export, GridJsonRoundTrips) {
  CellGrid<3> grid({5, 3, 2}, {80, 80, 80}, {2, 2, 2});
  grid.Fill([](const Cell<3>& c) { return (c[0] + c[1] + c[2]) % 3 != 0; }, 1);
  const nlohmann::json json = GridToJson(grid);
  EXPECT_EQ(json["cells"], grid.Count());
  const CellGrid<3> back = GridFromJson<3>(json);
  EXPECT_EQ(back.size(), grid.size());
  EXPECT_EQ(back.offset(), grid.offset());
  for (std::int64_t i = 0; i < grid.cell_count(); ++i)
    EXPECT_EQ(back.Contains(back.CellAt(i)), grid.Contains(grid.CellAt(i)));
}

TEST(Export, TaskFilesLetAToolRecomputeTheCost) {
  const auto dir = TempDirectory("task");
  const auto problem = MazeProblem<2>::Create({});
  std::vector<double> x(14);
  for (int i = 0; i < 7; ++i) x[2 * i] = x[2 * i + 1] = -95 + 22.5 * (i + 1);
  const auto files = ExportTask(*problem, dir.string(), {x});
  ASSERT_EQ(files.size(), 3u);  // task.json, free.json, trajectory_0.json
  std::ifstream task_file(dir / "task.json");
  const nlohmann::json task = nlohmann::json::parse(task_file);
  EXPECT_EQ(task["problem"], "maze2d");
  EXPECT_EQ(task["start"], (std::vector<double>{-95, -95}));
  EXPECT_EQ(task["workspace_grid"], "free.json");
  std::ifstream grid_file(dir / "free.json");
  const CellGrid<2> grid = GridFromJson<2>(nlohmann::json::parse(grid_file));
  EXPECT_EQ(grid.Count(), problem->workspace().Count());
  std::ifstream trajectory_file(dir / "trajectory_0.json");
  const nlohmann::json trajectory = nlohmann::json::parse(trajectory_file);
  EXPECT_DOUBLE_EQ(trajectory["penalised_cost"].get<double>(), problem->Evaluate(x));
  EXPECT_EQ(trajectory["vertices"].size(), 9u);
  EXPECT_THROW(ExportTask(*problem, dir.string(), {{1.0, 2.0}}), InputError);
  std::filesystem::remove_all(dir);
}

// The delta tasks also export the obstacle's image in joint space, listed with the other sets,
// disjoint from A_theta.
TEST(Export, DeltaTasksExportTheObstaclesImage) {
  const auto dir = TempDirectory("image");
  const auto problem = CoarseDelta2d();
  const auto files = ExportTask(*problem, dir.string());
  EXPECT_EQ(files.size(), 7u);  // task, A_theta, A_P (+ stl), A_P_free (+ stl), C_theta
  std::ifstream task_file(dir / "task.json");
  const nlohmann::json task = nlohmann::json::parse(task_file);
  ASSERT_EQ(task["grids"].size(), 4u);
  EXPECT_EQ(task["grids"][3]["name"], "C_theta");
  EXPECT_EQ(task["grids"][3]["file"], "C_theta.json");
  std::ifstream image_file(dir / "C_theta.json");
  const CellGrid<2> image = GridFromJson<2>(nlohmann::json::parse(image_file));
  const CellGrid<2> expected =
      problem->output_workspace().JointSlice(0.0, 2.0, 1, JointSet::kObstacleImage);
  EXPECT_EQ(image.Count(), expected.Count());
  EXPECT_GT(image.Count(), 0);
  image.ForEachMember([&](const Cell<2>& cell) {
    EXPECT_TRUE(expected.Contains(cell));
    EXPECT_FALSE(problem->workspace().Contains(cell));
  });
  EXPECT_FALSE(std::filesystem::exists(dir / "C_theta.stl"));
  std::filesystem::remove_all(dir);
}

// Without `stl`, the 3D sets are exported as JSON only (the figures' default: the STL of
// delta3d's sets are tens of MB); the JSON holds the same cells.
TEST(Export, StlBoundariesAreOptIn) {
  const auto dir = TempDirectory("no-stl");
  const auto problem = CoarseDelta2d();
  const auto files = ExportTask(*problem, dir.string(), {}, 1, /*stl=*/false);
  EXPECT_EQ(files.size(), 5u);  // task, A_theta, A_P, A_P_free, C_theta
  for (const auto& file : files) EXPECT_EQ(std::filesystem::path(file.path).extension(), ".json");
  EXPECT_FALSE(std::filesystem::exists(dir / "A_P.stl"));
  EXPECT_FALSE(std::filesystem::exists(dir / "A_P_free.stl"));
  std::ifstream grid_file(dir / "A_P.json");
  EXPECT_EQ(GridFromJson<3>(nlohmann::json::parse(grid_file)).Count(),
            problem->output_workspace().reachable().Count());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace trajbench
