#include "trajbench/problems/register.h"

#include "trajbench/problems/test_functions.h"

namespace trajbench {

void RegisterBuiltinProblems(ProblemRegistry& registry) { RegisterTestFunctions(registry); }

}  // namespace trajbench
