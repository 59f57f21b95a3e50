#pragma once

#include "trajbench/core/registry.h"

namespace trajbench {

// Adds every problem that ships with trajbench to `registry`.
void RegisterBuiltinProblems(ProblemRegistry& registry);

}  // namespace trajbench
