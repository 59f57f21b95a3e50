// Registers "pso", which is built in: refused by name.
#include <memory>

#include "trajbench/cli/plugin.h"
#include "trajbench/core/registry.h"

namespace {
void Register(trajbench::Registries& registries) {
  auto entry = trajbench::RegistryEntry<trajbench::Algorithm>{};
  entry.name = "pso";
  entry.description = "a second pso";
  registries.algorithms.Add(entry);
}
}  // namespace

TRAJBENCH_PLUGIN("test-duplicate", Register)
