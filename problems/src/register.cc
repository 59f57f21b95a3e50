#include "trajbench/problems/register.h"

#include "trajbench/problems/benchmark_functions.h"
#include "trajbench/problems/delta_tasks.h"
#include "trajbench/problems/maze.h"
#include "trajbench/problems/maze3d.h"

namespace trajbench {

void RegisterBuiltinProblems(ProblemRegistry& registry) {
  RegisterTestFunctions(registry);
  RegisterDeltaTasks(registry);
  RegisterMaze(registry);
  RegisterMaze3d(registry);
}

}  // namespace trajbench
