# The paper's experiments (experiments/*.json) travel inside the library, so that an installed
# `trajbench reproduce` needs no source tree.
set(experiments ${PROJECT_SOURCE_DIR}/experiments)
trajbench_embed_text(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/paper_specs.cc NAMESPACE trajbench::detail
  ENTRIES kPaperSpecJson ${experiments}/paper.json
          kPaperQuickSpecJson ${experiments}/paper-quick.json
          kPagmoPeersSpecJson ${experiments}/pagmo-peers.json)
# The benchmark suites (issue #18), for `trajbench run --suite NAME`.
trajbench_embed_text(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/suite_specs.cc NAMESPACE trajbench::detail
  ENTRIES kSuiteTrajbenchV1Json ${experiments}/suites/trajbench-v1.json)

# The suites' archives (harness/archive.h): in the source tree, and where they are installed.
set(TRAJBENCH_SOURCE_ARCHIVE_DIR ${experiments}/archive)
set(TRAJBENCH_INSTALLED_ARCHIVE_DIR ${CMAKE_INSTALL_FULL_DATADIR}/trajbench/archive)
configure_file(src/archive_dirs.cc.in ${CMAKE_CURRENT_BINARY_DIR}/archive_dirs.cc @ONLY)

if(TRAJBENCH_MPI)
  set(mpi_source src/mpi_runner.cc)  # the one file with <mpi.h>
else()
  set(mpi_source src/mpi_none.cc)
endif()
trajbench_library(harness
  SOURCES src/archive.cc ${CMAKE_CURRENT_BINARY_DIR}/archive_dirs.cc src/merge.cc ${mpi_source} src/paper.cc src/progress.cc src/registries.cc src/runner.cc
          src/shard.cc src/spec.cc src/suite.cc src/task_export.cc ${CMAKE_CURRENT_BINARY_DIR}/paper_specs.cc
          ${CMAKE_CURRENT_BINARY_DIR}/suite_specs.cc
  DEPENDS trajbench::core trajbench::problems trajbench::algorithms trajbench::results Threads::Threads)
if(TRAJBENCH_MPI)
  target_link_libraries(trajbench_harness PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(trajbench_harness PRIVATE ZLIB::ZLIB)  # the archive's trials.jsonl.gz
install(FILES ${experiments}/paper.json ${experiments}/paper-quick.json
              ${experiments}/pagmo-peers.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/trajbench/experiments)
install(FILES ${experiments}/suites/trajbench-v1.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/trajbench/experiments/suites)
if(EXISTS ${experiments}/archive)
  install(DIRECTORY ${experiments}/archive/ DESTINATION ${CMAKE_INSTALL_DATADIR}/trajbench/archive)
endif()
