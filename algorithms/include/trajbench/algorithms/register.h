#pragma once

#include "trajbench/core/registry.h"

namespace trajbench {

// Adds every algorithm that ships with trajbench to `registry`.
void RegisterBuiltinAlgorithms(AlgorithmRegistry& registry);

}  // namespace trajbench
