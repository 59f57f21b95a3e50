trajbench_library(problems
  SOURCES src/cell_grid.cc src/clearance.cc src/delta_robot.cc src/delta_tasks.cc src/delta_workspace.cc
          src/export.cc src/maze.cc src/reference_cost.cc src/register.cc src/test_functions.cc
          src/trajectory_problem.cc
  DEPENDS trajbench::core)
