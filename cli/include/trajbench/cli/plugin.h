#pragma once

// A plugin is a shared library that `trajbench --plugin PATH.so` (or TRAJBENCH_PLUGINS) loads.
// It exports one C function, made by TRAJBENCH_PLUGIN, that returns the plugin's description;
// the host checks the ABI and the trajbench version it was built against before it calls the
// registration function, and refuses a plugin that registers a name that exists.
//
//   void Register(trajbench::Registries& registries) {
//     registries.algorithms.Add(trajbench::MakeEntry<trajbench::Algorithm, MyOptions>(...));
//   }
//   TRAJBENCH_PLUGIN("my-algorithm", Register)

#include <string>

#include "trajbench/core/version.h"
#include "trajbench/harness/registries.h"

namespace trajbench {

// Raised when the layout of TrajbenchPluginInfo or the registration signature changes.
inline constexpr int kPluginAbiVersion = 1;

}  // namespace trajbench

extern "C" {
struct TrajbenchPluginInfo {
  int abi_version;                // kPluginAbiVersion of the headers the plugin was built with
  const char* trajbench_version;  // kVersion of those headers: C++ classes change between versions
  const char* name;               // the plugin's own name, recorded in the manifest
  void (*register_entries)(trajbench::Registries& registries);  // may throw
};
}

// The one symbol the host looks up.
#define TRAJBENCH_PLUGIN_SYMBOL "trajbench_plugin_info"

#define TRAJBENCH_PLUGIN(plugin_name, register_function)                                 \
  extern "C" __attribute__((visibility("default"))) const TrajbenchPluginInfo*           \
  trajbench_plugin_info() {                                                              \
    static const std::string version(trajbench::kVersion);                               \
    static const TrajbenchPluginInfo info{trajbench::kPluginAbiVersion, version.c_str(), \
                                          plugin_name, &register_function};              \
    return &info;                                                                        \
  }
