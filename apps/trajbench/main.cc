// trajbench: benchmarking optimisation algorithms on delta-robot trajectory planning. The whole
// command line is the CLI library's (trajbench/cli/cli.h); this program gives it the built-ins.
#include "trajbench/cli/cli.h"

int main(int argc, char** argv) {
  return trajbench::RunCli(argc, argv, trajbench::Registries::Builtin());
}
