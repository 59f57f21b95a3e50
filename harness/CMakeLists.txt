if(TRAJBENCH_MPI)
  set(mpi_source src/mpi_runner.cc)  # the one file with <mpi.h>
else()
  set(mpi_source src/mpi_none.cc)
endif()
trajbench_library(harness
  SOURCES src/merge.cc ${mpi_source} src/paper.cc src/progress.cc src/registries.cc src/runner.cc
          src/shard.cc src/spec.cc src/task_export.cc
  DEPENDS trajbench::core trajbench::problems trajbench::algorithms trajbench::results Threads::Threads)
if(TRAJBENCH_MPI)
  target_link_libraries(trajbench_harness PRIVATE MPI::MPI_CXX)
endif()
