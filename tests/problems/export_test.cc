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

TEST(Export, StlHasOneSquarePerBoundaryFace) {
  const auto dir = TempDirectory("stl");
  std::filesystem::create_directories(dir);
  CellGrid<3> grid({4, 4, 4}, {0, 0, 0}, {10, 10, 10});
  grid.Set({1, 1, 1});
  EXPECT_EQ(WriteBoundaryStl(grid, (dir / "one.stl").string()), 12);  // 6 faces
  grid.Set({2, 1, 1});
  EXPECT_EQ(WriteBoundaryStl(grid, (dir / "two.stl").string()), 20);  // the shared face dropped
  // A full 4 x 4 x 4 block: only its 6 * 16 outer faces.
  grid.Fill([](const Cell<3>&) { return true; }, 1);
  EXPECT_EQ(WriteBoundaryStl(grid, (dir / "block.stl").string()), 2 * 6 * 16);
  EXPECT_EQ(std::filesystem::file_size(dir / "block.stl"), 84u + 50u * 192u);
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
  const auto problem = MazeProblem::Create({});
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
// disjoint from A_theta (a coarse delta2d keeps the test fast).
TEST(Export, DeltaTasksExportTheObstaclesImage) {
  const auto dir = TempDirectory("image");
  Delta2dOptions options;
  options.resolution = 2;
  options.cell_mm = 20;
  const auto problem = Delta2dProblem::Create(options);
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

}  // namespace
}  // namespace trajbench
