#pragma once

// Trials across MPI ranks: with it, `mpirun -np N PROGRAM run SPEC -o DIR` hands the trials out
// from rank 0 to the other ranks, which run them; rank 0 alone writes the result folder.

namespace trajbench {

// Call once at the start of main, before RunCli (trajbench/cli/cli.h); the installed trajbench
// program does. Defined in trajbench::mpi, which alone needs MPI: a program of your own gets
// it with find_package(trajbench COMPONENTS mpi) and target_link_libraries(... trajbench::mpi).
// In a trajbench built with -DTRAJBENCH_MPI=OFF it does nothing.
void EnableMpi();

}  // namespace trajbench
