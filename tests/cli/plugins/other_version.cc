// Claims to be built against another trajbench (the ABI of this one, the version of none).
#include "trajbench/cli/plugin.h"

namespace {
void Register(trajbench::Registries&) {}
}  // namespace

extern "C" __attribute__((visibility("default"))) const TrajbenchPluginInfo*
trajbench_plugin_info() {
  static const TrajbenchPluginInfo info{trajbench::kPluginAbiVersion, "0.0.1", "test-old",
                                        &Register};
  return &info;
}
