#pragma once

#include <string>
#include <vector>

#include "trajbench/harness/registries.h"
#include "trajbench/harness/runner.h"

namespace trajbench::cli {

// Loads each plugin (a path to a shared library made with TRAJBENCH_PLUGIN) and adds what it
// registers to `registries`. Throws InputError naming the plugin and the reason (no such file,
// not loadable, no registration symbol, another ABI or trajbench version, throws while
// registering, registers a name that exists) before anything of it is added. The libraries
// stay loaded until the process ends: their factories live in them.
std::vector<PluginRecord> LoadPlugins(const std::vector<std::string>& paths,
                                      Registries& registries);

// Takes every `--plugin PATH` and `--plugin=PATH` out of argv (so that the commands never see
// them), then appends the `:`-separated paths of `environment` (TRAJBENCH_PLUGINS; may be null).
// InputError for a `--plugin` without a path.
std::vector<std::string> TakePluginArguments(std::vector<char*>& argv, const char* environment);

}  // namespace trajbench::cli
