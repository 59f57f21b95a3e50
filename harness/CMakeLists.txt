# The paper's experiments (experiments/*.json) travel inside the library, so that an installed
# `trajbench reproduce` needs no source tree.
set(experiments ${PROJECT_SOURCE_DIR}/experiments)
trajbench_embed_text(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/paper_specs.cc NAMESPACE trajbench::detail
  ENTRIES kPaperSpecJson ${experiments}/paper.json
          kPaperQuickSpecJson ${experiments}/paper-quick.json
          kPagmoPeersSpecJson ${experiments}/pagmo-peers.json)
# The benchmark suites (docs/suite.md), for `trajbench run --suite NAME`.
trajbench_embed_text(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/suite_specs.cc NAMESPACE trajbench::detail
  ENTRIES kSuiteTrajbenchV1Json ${experiments}/suites/trajbench-v1.json)

# The suites' archives (harness/archive.h): in the source tree, and where they are installed.
set(TRAJBENCH_SOURCE_ARCHIVE_DIR ${experiments}/archive)
set(TRAJBENCH_INSTALLED_ARCHIVE_DIR ${CMAKE_INSTALL_FULL_DATADIR}/trajbench/archive)
configure_file(src/archive_dirs.cc.in ${CMAKE_CURRENT_BINARY_DIR}/archive_dirs.cc @ONLY)

trajbench_library(harness
  SOURCES src/archive.cc ${CMAKE_CURRENT_BINARY_DIR}/archive_dirs.cc src/catalogue.cc src/merge.cc
          src/mpi.cc src/paper.cc src/progress.cc src/registries.cc src/runner.cc src/shard.cc
          src/spec.cc src/suite.cc src/task_export.cc src/trial_process.cc
          ${CMAKE_CURRENT_BINARY_DIR}/paper_specs.cc ${CMAKE_CURRENT_BINARY_DIR}/suite_specs.cc
  DEPENDS trajbench::core trajbench::problems trajbench::algorithms trajbench::results Threads::Threads)

# trajbench::mpi: EnableMpi() (trajbench/harness/mpi.h) and the MPI runner behind it, the one
# library that links MPI, so that a consumer of trajbench::harness or ::cli needs no MPI. Its
# own export set, loaded by find_package(trajbench COMPONENTS mpi), which alone finds MPI.
if(TRAJBENCH_MPI)
  add_library(trajbench_mpi STATIC src/mpi_runner.cc)  # the one file with <mpi.h>
  target_link_libraries(trajbench_mpi PUBLIC trajbench::harness PRIVATE MPI::MPI_CXX)
else()
  add_library(trajbench_mpi STATIC src/mpi_off.cc)
  target_link_libraries(trajbench_mpi PUBLIC trajbench::harness)
endif()
add_library(trajbench::mpi ALIAS trajbench_mpi)
set_target_properties(trajbench_mpi PROPERTIES EXPORT_NAME mpi POSITION_INDEPENDENT_CODE ON)
trajbench_warnings(trajbench_mpi)
install(TARGETS trajbench_mpi EXPORT trajbenchMpiTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
target_link_libraries(trajbench_harness PRIVATE ZLIB::ZLIB)  # the archive's trials.jsonl.gz
install(FILES ${experiments}/paper.json ${experiments}/paper-quick.json
              ${experiments}/pagmo-peers.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/trajbench/experiments)
install(FILES ${experiments}/suites/trajbench-v1.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/trajbench/experiments/suites)
if(EXISTS ${experiments}/archive)
  install(DIRECTORY ${experiments}/archive/ DESTINATION ${CMAKE_INSTALL_DATADIR}/trajbench/archive)
endif()
