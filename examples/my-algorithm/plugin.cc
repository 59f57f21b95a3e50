// The plugin: `trajbench --plugin es11_plugin.so run spec.json ...`
#include "trajbench/cli/plugin.h"

#include "es11.h"

TRAJBENCH_PLUGIN("my-algorithm", my::RegisterMyAlgorithms)
