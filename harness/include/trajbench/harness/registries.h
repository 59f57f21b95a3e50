#pragma once

#include "trajbench/core/registry.h"

namespace trajbench {

// The problem and algorithm registries that an experiment draws from.
struct Registries {
  ProblemRegistry problems{"problem"};
  AlgorithmRegistry algorithms{"algorithm"};

  // Every problem and algorithm that ships with trajbench.
  static const Registries& Builtin();
};

}  // namespace trajbench
