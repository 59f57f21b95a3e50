// Claims another plugin ABI.
#include "trajbench/cli/plugin.h"

namespace {
void Register(trajbench::Registries&) {}
}  // namespace

extern "C" __attribute__((visibility("default"))) const TrajbenchPluginInfo*
trajbench_plugin_info() {
  static const TrajbenchPluginInfo info{trajbench::kPluginAbiVersion + 1, "0.1.0", "test-abi",
                                        &Register};
  return &info;
}
