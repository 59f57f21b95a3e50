#pragma once

#include "trajbench/harness/registries.h"

namespace trajbench {

// The stock `trajbench` command line over `registries`: every command, flag, message and exit
// code of the installed program. A user's own main copies Registries::Builtin(), adds entries
// and calls this; plugins named by --plugin or TRAJBENCH_PLUGINS are added to a copy of
// `registries` before any command runs. Returns the process exit code (docs/experiments.md).
int RunCli(int argc, char** argv, const Registries& registries);

}  // namespace trajbench
