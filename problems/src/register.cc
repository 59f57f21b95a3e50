#include "trajbench/problems/register.h"

#include "trajbench/problems/benchmark_functions.h"
#include "trajbench/problems/delta_tasks.h"
#include "trajbench/problems/maze.h"

namespace trajbench {

void RegisterBuiltinProblems(ProblemRegistry& registry) {
  RegisterTestFunctions(registry);
  RegisterDeltaTasks(registry);
  RegisterMaze(registry);  // maze2d, maze3d
}

}  // namespace trajbench
