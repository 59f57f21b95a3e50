// Throws while registering.
#include <stdexcept>

#include "trajbench/cli/plugin.h"

namespace {
void Register(trajbench::Registries&) { throw std::runtime_error("licence file not found"); }
}  // namespace

TRAJBENCH_PLUGIN("test-throws", Register)
