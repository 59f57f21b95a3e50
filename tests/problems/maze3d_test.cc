#include <gtest/gtest.h>

#include "trajbench/core/error.h"
#include "trajbench/problems/detail/reference_cost.h"
#include "trajbench/problems/maze.h"
#include "trajbench/problems/register.h"

namespace trajbench {
namespace {

std::string ErrorOf(const nlohmann::json& options) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  try {
    registry.Create("maze3d", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A coarse instance keeps the tests quick: 40^3 cells of 2.5 deg.
Maze3dOptions Coarse() {
  Maze3dOptions options;
  options.resolution = 2.5;
  return options;
}

void ExpectGuarantees(const Maze3dOptions& options) {
  const auto problem = MazeProblem<3>::Create(options);
  const CellGrid<3>& grid = problem->workspace();
  const std::array<double, 3> start{options.start[0], options.start[1], options.start[2]};
  const std::array<double, 3> end{options.end[0], options.end[1], options.end[2]};
  EXPECT_TRUE(Connected<3>(grid, grid.CellOf(start), grid.CellOf(end)));
  EXPECT_FALSE(problem->SegmentInside(start, end)) << "seed " << options.seed;
  EXPECT_EQ(static_cast<int>(problem->obstacles().size()), options.obstacles);
  for (const MazeBox<3>& box : problem->obstacles()) {
    // Every box is outside the clearance of both ends.
    for (const auto& p : {start, end}) {
      double squared = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double d = std::max({box.low[axis] - p[axis], 0.0, p[axis] - box.high[axis]});
        squared += d * d;
      }
      EXPECT_GT(std::sqrt(squared), options.clearance);
    }
  }
}

TEST(Maze3d, DefaultInstance) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  const auto problem = registry.Create("maze3d");
  const auto& maze = dynamic_cast<const MazeProblem<3>&>(*problem);
  EXPECT_EQ(maze.dimension(), 9);  // n = 3, p = 3n
  EXPECT_EQ(maze.workspace().size(), (Cell<3>{100, 100, 100}));
  EXPECT_EQ(maze.bounds().lower, std::vector<double>(9, -50.0));
  ExpectGuarantees(Maze3dOptions{});
  // Every cell whose centre is inside a box is blocked, every other one free.
  for (int k = 0; k < 100; k += 3)
    for (int j = 0; j < 100; j += 3)
      for (int i = 0; i < 100; ++i) {
        const double x = -49.5 + i, y = -49.5 + j, z = -49.5 + k;
        bool covered = false;
        for (const MazeBox<3>& b : maze.obstacles())
          covered = covered || (x > b.low[0] && x < b.high[0] && y > b.low[1] && y < b.high[1] &&
                                z > b.low[2] && z < b.high[2]);
        ASSERT_EQ(maze.workspace().Contains({i, j, k}), !covered) << i << " " << j << " " << k;
      }
}

TEST(Maze3d, SeedsGiveADeterministicFamily) {
  Maze3dOptions options = Coarse();
  const Maze<3> first = GenerateMaze(options);
  EXPECT_EQ(GenerateMaze(options).obstacles, first.obstacles);
  for (std::int64_t seed = 2; seed <= 8; ++seed) {
    options.seed = seed;
    EXPECT_NE(GenerateMaze(options).obstacles, first.obstacles);
    ExpectGuarantees(options);
  }
  options.obstacles = 60;
  ExpectGuarantees(options);
}

TEST(Maze3d, ReferenceCostAgrees) {
  const auto problem = MazeProblem<3>::Create(Coarse());
  Rng rng(18);
  for (int i = 0; i < 100; ++i) {
    std::vector<double> x(9);
    for (auto& v : x) v = rng.Uniform(-50.0, 50.0);
    EXPECT_EQ(problem->Evaluate(x), detail::ReferencePenalisedCost(*problem, x)) << i;
  }
}

TEST(Maze3d, RefusesBadInstances) {
  EXPECT_EQ(ErrorOf({{"start", {60, 0, 0}}}),
            "maze3d.start = (60, 0, 0) deg: outside the domain [-50, 50]^3");
  EXPECT_NE(ErrorOf({{"half_width", 100}, {"resolution", 0.5}}).find("more than 256 cells a side"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"min_size", 40}, {"max_size", 30}}).find("must not exceed"),
            std::string::npos);
  // No obstacle: the straight line is free, so no instance qualifies.
  EXPECT_EQ(ErrorOf({{"obstacles", 0}, {"resolution", 5}}),
            "maze3d.seed = 1: no instance with a free path and a blocked straight line in 200 "
            "draws; change the seed or the obstacles");
}

}  // namespace
}  // namespace trajbench
