#include "trajbench/problems/maze.h"

#include <gtest/gtest.h>

#include "trajbench/core/error.h"
#include "trajbench/problems/detail/reference_cost.h"
#include "trajbench/problems/register.h"

namespace trajbench {
namespace {

void ExpectGuarantees(const MazeOptions& options) {
  const auto problem = MazeProblem<2>::Create(options);
  const CellGrid<2>& grid = problem->workspace();
  const std::array<double, 2> start{options.start[0], options.start[1]};
  const std::array<double, 2> end{options.end[0], options.end[1]};
  EXPECT_TRUE(grid.Contains(grid.CellOf(start)));
  EXPECT_TRUE(grid.Contains(grid.CellOf(end)));
  EXPECT_TRUE(Connected<2>(grid, grid.CellOf(start), grid.CellOf(end)));
  EXPECT_FALSE(problem->SegmentInside(start, end));
  EXPECT_EQ(static_cast<int>(problem->obstacles().size()), options.obstacles);
  const double blocked = 1.0 - static_cast<double>(grid.Count()) / grid.cell_count();
  EXPECT_GT(blocked, 0.15) << "seed " << options.seed;
  EXPECT_LT(blocked, 0.6) << "seed " << options.seed;
}

TEST(Maze, CanonicalInstance) {
  ProblemRegistry registry("problem");
  RegisterBuiltinProblems(registry);
  const auto problem = registry.Create("maze2d");
  const auto& maze = dynamic_cast<const MazeProblem<2>&>(*problem);
  EXPECT_EQ(maze.dimension(), 14);  // n = 7
  EXPECT_EQ(maze.bounds().lower, std::vector<double>(14, -100.0));
  EXPECT_EQ(maze.workspace().size(), (Cell<2>{200, 200}));
  ExpectGuarantees(MazeOptions{});
  // Every cell covered by a rectangle is blocked, every other one free.
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 200; ++i) {
      const double x = -99.5 + i, y = -99.5 + j;
      bool covered = false;
      for (const MazeBox<2>& r : maze.obstacles())
        covered = covered || (x > r.low[0] && x < r.high[0] && y > r.low[1] && y < r.high[1]);
      ASSERT_EQ(maze.workspace().Contains({i, j}), !covered) << i << " " << j;
    }
}

TEST(Maze, SeedsGiveADeterministicFamily) {
  MazeOptions options;
  const Maze<2> first = GenerateMaze(options);
  EXPECT_EQ(GenerateMaze(options).obstacles, first.obstacles);  // same seed, same instance
  for (std::int64_t seed = 2; seed <= 25; ++seed) {
    options.seed = seed;
    EXPECT_NE(GenerateMaze(options).obstacles, first.obstacles);
    ExpectGuarantees(options);
  }
}

TEST(Maze, ReferenceCostAgrees) {
  const auto problem = MazeProblem<2>::Create({});
  Rng rng(8);
  for (int i = 0; i < 300; ++i) {
    std::vector<double> x(14);
    for (double& v : x) v = rng.Uniform(-100, 100);
    EXPECT_DOUBLE_EQ(problem->Evaluate(x), detail::ReferencePenalisedCost<2>(*problem, x));
  }
}

TEST(Maze, RefusesBadInput) {
  MazeOptions options;
  options.start = {-120, 0};
  try {
    MazeProblem<2>::Create(options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "maze2d.start = (-120, 0) mm: outside the domain [-100, 100]^2");
  }
  // Impossible to block the straight line with no obstacles at all.
  options = {};
  options.obstacles = 0;
  EXPECT_THROW(MazeProblem<2>::Create(options), InputError);
}

}  // namespace
}  // namespace trajbench
