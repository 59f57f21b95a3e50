// trajbench: benchmarking optimisation algorithms on delta-robot trajectory planning. The whole
// command line is the CLI library's (trajbench/cli/cli.h); this program gives it the built-ins
// and MPI (trajbench/harness/mpi.h), for `mpirun -np N trajbench run`.
#include "trajbench/cli/cli.h"
#include "trajbench/harness/mpi.h"

int main(int argc, char** argv) {
  trajbench::EnableMpi();
  return trajbench::RunCli(argc, argv, trajbench::Registries::Builtin());
}
