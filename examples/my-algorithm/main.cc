// Your own trajbench: the stock command line with every built-in and es11.
#include "es11.h"
#include "trajbench/cli/cli.h"

int main(int argc, char** argv) {
  trajbench::Registries registries = trajbench::Registries::Builtin();  // a copy
  my::RegisterMyAlgorithms(registries);
  return trajbench::RunCli(argc, argv, registries);
}
