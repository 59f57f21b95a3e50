find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary; one test file per source file, in the folder of the library it tests.
add_executable(trajbench_tests
  core/algorithm_test.cc
  core/enum_names_test.cc
  core/evaluator_test.cc
  core/json_test.cc
  core/options_test.cc
  core/parse_test.cc
  core/problem_test.cc
  core/registry_test.cc
  core/rng_test.cc
  problems/cell_grid_test.cc
  problems/clearance_test.cc
  problems/delta_robot_test.cc
  problems/delta_tasks_test.cc
  problems/delta_workspace_test.cc
  problems/export_test.cc
  problems/maze_test.cc
  problems/maze3d_test.cc
  problems/reference_cost_test.cc
  problems/segment_cells_test.cc
  problems/benchmark_functions_test.cc
  problems/trajectory_problem_test.cc
  algorithms/conformance_test.cc
  algorithms/external_test.cc
  algorithms/ga_test.cc
  algorithms/grid_neighbours_test.cc
  algorithms/gwo_test.cc
  algorithms/nlopt_baselines_test.cc
  algorithms/ompl_planners_test.cc
  algorithms/pagmo_peers_test.cc
  algorithms/population_test.cc
  algorithms/pso_test.cc
  algorithms/random_search_test.cc
  algorithms/restart_test.cc
  algorithms/staged_test.cc
  harness/catalogue_test.cc
  harness/merge_test.cc
  harness/mpi_test.cc
  harness/one_reader_test.cc
  harness/progress_test.cc
  harness/runner_test.cc
  harness/shard_test.cc
  harness/task_export_test.cc
  harness/spec_test.cc
  harness/paper_test.cc
  harness/suite_test.cc
  results/anytime_test.cc
  results/compare_test.cc
  results/format_test.cc
  results/ioh_export_test.cc
  results/statistics_test.cc
  results/success_test.cc
  results/ground_truth_test.cc
  results/reference_gap_test.cc
  results/report_test.cc
  results/suite_report_test.cc
  results/result_folder_test.cc
  results/trial_record_test.cc
  cli/plugin_loader_test.cc
  cli/sha256_test.cc
)
target_link_libraries(trajbench_tests PRIVATE trajbench::harness trajbench::results
                                              trajbench::cli trajbench::testing
                                              GTest::gtest GTest::gtest_main)
# The private headers of results/ (format.h, reference_gap.h) have tests of their own.
target_include_directories(trajbench_tests PRIVATE ${PROJECT_SOURCE_DIR}/results/src)
# Tests of a library's private pieces include them by path: "algorithms/src/population.h".
target_include_directories(trajbench_tests PRIVATE ${PROJECT_SOURCE_DIR})
# The planners' grid neighbours are an OMPL structure: that test alone sees OMPL's headers.
# (as system headers, as the planners library sees them: not "/usr/include" before the
# compiler's own, which breaks #include_next).
set(TRAJBENCH_OMPL_SYSTEM_INCLUDES "")
foreach(dir IN LISTS OMPL_INCLUDE_DIRS)
  if(NOT dir STREQUAL "/usr/include")
    list(APPEND TRAJBENCH_OMPL_SYSTEM_INCLUDES "-isystem${dir}")
  endif()
endforeach()
set_source_files_properties(algorithms/grid_neighbours_test.cc PROPERTIES
                            COMPILE_OPTIONS "${TRAJBENCH_OMPL_SYSTEM_INCLUDES}")

# The reference optima: the solver and the committed references, in a binary of
# their own so that `ctest -R reference` runs them alone (they build the tasks' workspaces).
add_executable(trajbench_reference_tests
  problems/committed_reference_test.cc
  reference/bracket_test.cc
  reference/geodesic3d_test.cc
  reference/solve2d_test.cc
  reference/solve3d_test.cc
)
target_link_libraries(trajbench_reference_tests PRIVATE trajbench::reference trajbench::problems
                                                        GTest::gtest GTest::gtest_main)
target_include_directories(trajbench_reference_tests PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/
# The committed baseline's trials are read from the source tree.
target_compile_definitions(trajbench_reference_tests
                           PRIVATE TRAJBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
trajbench_warnings(trajbench_reference_tests)
gtest_discover_tests(trajbench_reference_tests TEST_PREFIX "reference." DISCOVERY_TIMEOUT 60)
trajbench_warnings(trajbench_tests)
# external_test.cc runs the protocol clients next to it.
target_compile_definitions(trajbench_tests PRIVATE
  TRAJBENCH_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(trajbench_tests DISCOVERY_TIMEOUT 60)

# Plugins for the loader's tests (tests/cli/plugins): one that works and one per refusal.
include(${PROJECT_SOURCE_DIR}/cmake/TrajbenchPlugin.cmake)
foreach(plugin good duplicate throws no_symbol other_version other_abi misbehave)
  trajbench_add_plugin(test_plugin_${plugin} SOURCES cli/plugins/${plugin}.cc)
  set_target_properties(test_plugin_${plugin} PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                                         ${CMAKE_CURRENT_BINARY_DIR}/plugins)
  add_dependencies(trajbench_tests test_plugin_${plugin})
endforeach()
# The loader's internals (cli/src) are tested directly.
target_include_directories(trajbench_tests PRIVATE ${PROJECT_SOURCE_DIR}/cli/src)
target_compile_definitions(trajbench_tests PRIVATE
  TRAJBENCH_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")
# The runner's isolated trials are served by the trajbench program (`trial-worker`).
target_compile_definitions(trajbench_tests PRIVATE TRAJBENCH_CLI="$<TARGET_FILE:trajbench>")
add_dependencies(trajbench_tests trajbench)

# Tests, or the parts of tests, that run no compiled code of this tree (Python over source
# files, a plotting script rerun) run in the release tree only: a sanitizer tree (ASan, TSan)
# would repeat them to the byte.
set(TRAJBENCH_PLAIN_TREE ON)
set(TRAJBENCH_TREE_KIND "")
if(TRAJBENCH_SANITIZE OR TRAJBENCH_TSAN)
  set(TRAJBENCH_PLAIN_TREE OFF)
  set(TRAJBENCH_TREE_KIND sanitized)
endif()

# The command line: exit codes and messages (tests/apps/cli_test.sh).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:trajbench>)
# --plugin through the command line: refusals, the manifest, --resume, report, compare.
add_test(NAME cli_plugins COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/plugin_test.sh
                                  $<TARGET_FILE:trajbench> ${CMAKE_CURRENT_BINARY_DIR}/plugins)

# Contained trials: a misbehaving plugin next to a healthy algorithm, interrupts, isolation's
# results (tests/apps/contain_test.sh).
add_test(NAME cli_contain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/contain_test.sh
                                  $<TARGET_FILE:trajbench> ${CMAKE_CURRENT_BINARY_DIR}/plugins
                                  ${TRAJBENCH_TREE_KIND})
set_tests_properties(cli_contain PROPERTIES TIMEOUT 300)

# report --figures (tests/apps/figures_test.sh); skipped (77) without a matplotlib interpreter.
add_test(NAME figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/figures_test.sh
                              $<TARGET_FILE:trajbench> ${PROJECT_SOURCE_DIR}/scripts/find_python.sh
                              ${TRAJBENCH_TREE_KIND})
set_tests_properties(figures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The anytime analysis against numpy (tests/results/anytime_check.sh); skipped (77) without numpy.
# report.html in headless Chromium (Debian's chromium, driven by playwright-core from web/).
add_test(NAME report_page COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/web/report_page_test.sh
                                  $<TARGET_FILE:trajbench> ${PROJECT_SOURCE_DIR})
set_tests_properties(report_page PROPERTIES TIMEOUT 300)
add_test(NAME anytime_numpy COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results/anytime_check.sh
                                    $<TARGET_FILE:trajbench> ${PROJECT_SOURCE_DIR}/scripts/find_python.sh
                                    ${PROJECT_SOURCE_DIR})
set_tests_properties(anytime_numpy PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The generated reference pages (docs/reference/: cli.md, problems.md, algorithms.md, spec.md)
# against what this tree's trajbench prints now: fails naming each stale page and the command
# that refreshes them (make reference-docs). A few runs of the program, so seconds.
if(TRAJBENCH_PLAIN_TREE)
  add_test(NAME docs.reference_is_current
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/gen_reference.py
                   --trajbench $<TARGET_FILE:trajbench> --check ${PROJECT_SOURCE_DIR}/docs/reference)
  set_tests_properties(docs.reference_is_current PROPERTIES TIMEOUT 60)
endif()

# The guide's "Adding an algorithm" shows examples/my-algorithm's files verbatim
# (tests/install/readme_sync.py).
if(TRAJBENCH_PLAIN_TREE)
  add_test(NAME readme_example
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install/readme_sync.py
                   ${PROJECT_SOURCE_DIR}/docs/adding-an-algorithm.md ${PROJECT_SOURCE_DIR}/examples/my-algorithm)
endif()

# The examples of README.md and docs/*.md: every sh, bash, console and python block runs with
# this trajbench first on PATH (output compared where the block shows it), or is marked
# <!-- not run: REASON --> (tests/docs/run_examples.py).
if(TRAJBENCH_PLAIN_TREE)
  set(TRAJBENCH_DOCS_PYTHON "")
  if(TRAJBENCH_PYTHON_ENABLED)
    set(TRAJBENCH_DOCS_PYTHON --python ${TRAJBENCH_PYTHON_EXECUTABLE}
                              --python-path ${PROJECT_BINARY_DIR}/python)
  endif()
  add_test(NAME docs_examples
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_examples.py
                   ${PROJECT_SOURCE_DIR} --bin $<TARGET_FILE_DIR:trajbench> ${TRAJBENCH_DOCS_PYTHON})
  set_tests_properties(docs_examples PROPERTIES TIMEOUT 300)
endif()

# The guide's walkthrough (docs/adding-an-algorithm.md) against the installed package: install into a scratch prefix, build
# examples/my-algorithm with find_package(trajbench) (plugin, own main, conformance test), run
# its spec both ways and compare them (tests/install/example_test.sh). Slow (a second CMake
# project), so it can be skipped.
option(TRAJBENCH_TEST_INSTALL "Test find_package(trajbench) from an install" ON)
if(TRAJBENCH_TEST_INSTALL)
  add_test(NAME install_example
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/example_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/examples/my-algorithm ${CMAKE_COMMAND}
                   ${PROJECT_SOURCE_DIR}/scripts/find_python.sh)
  set_tests_properties(install_example PROPERTIES TIMEOUT 900 RUN_SERIAL ON ENVIRONMENT
                       "TRAJBENCH_EXAMPLE_LAUNCHER=${TRAJBENCH_COMPILER_CACHE}")
endif()

# cmake --install --component python --prefix P: every file under P, and importable from there
# (tests/install/python_install_test.sh).
if(TRAJBENCH_TEST_INSTALL AND TRAJBENCH_PYTHON_ENABLED)
  add_test(NAME install_python
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/python_install_test.sh
                   ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND} ${TRAJBENCH_PYTHON_EXECUTABLE}
                   ${TRAJBENCH_PYTHON_INSTALL_DIR})
  set_tests_properties(install_python PROPERTIES TIMEOUT 120)
endif()

# scripts/compare_benchmarks.py on synthetic Google Benchmark JSON files.
if(TRAJBENCH_PLAIN_TREE)
  add_test(NAME compare_benchmarks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/compare_benchmarks_test.sh
                   ${PROJECT_SOURCE_DIR}/scripts/compare_benchmarks.py)
endif()

# The Python package (tests/python/module_test.py), with the interpreter it was built for.
# Skipped (77) with the reason when no interpreter has numpy; a failure when one has numpy
# but the package was not built (pybind11 or the Python headers missing: scripts/setup.sh).
# The sanitizer build turns the package off (an ASan module needs ASan preloaded into python).
if(TRAJBENCH_PYTHON_ENABLED)
  add_test(NAME python
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                   TRAJBENCH_CLI=$<TARGET_FILE:trajbench> TRAJBENCH_BUILD_DIR=${PROJECT_BINARY_DIR}
                   TRAJBENCH_CMAKE=${CMAKE_COMMAND}
                   ${TRAJBENCH_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/module_test.py -v)
  set_tests_properties(python PROPERTIES TIMEOUT 600)
elseif(NOT TRAJBENCH_BUILD_PYTHON)
  add_test(NAME python COMMAND bash -c "echo 'python: skipped: TRAJBENCH_BUILD_PYTHON=OFF'; exit 77")
  set_tests_properties(python PROPERTIES SKIP_RETURN_CODE 77)
else()
  add_test(NAME python
           COMMAND bash -c "if py=$(bash '${PROJECT_SOURCE_DIR}/scripts/find_python.sh' numpy); then echo \"python: $py has numpy but the package was not built (TRAJBENCH_BUILD_PYTHON=OFF, or pybind11-dev / python3-dev missing: run scripts/setup.sh)\"; exit 1; fi; echo 'python: skipped: no Python interpreter with numpy (tried /usr/bin/python3, python3; install python3-numpy)'; exit 77")
  set_tests_properties(python PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Scale-out (tests/harness/scale_out_test.sh): shards merged, and with MPI mpirun
# -np 3 and 5 and killed ranks resumed, all against a single run (compare --mode exact).
add_test(NAME scale_out.shards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/scale_out_test.sh $<TARGET_FILE:trajbench> shards)
set_tests_properties(scale_out.shards PROPERTIES LABELS scale_out TIMEOUT 120)
# Not under the sanitizers, as a precaution (not tried: this branch did not build them):
# OpenMPI keeps allocations it never frees, which ASan's detect_leaks=1 (make sanitize) would
# report at every rank's exit.
if(TRAJBENCH_MPI AND NOT TRAJBENCH_SANITIZE AND NOT TRAJBENCH_TSAN)
  add_test(NAME scale_out.mpi
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/scale_out_test.sh $<TARGET_FILE:trajbench> mpi
                   ${MPIEXEC_EXECUTABLE})
  # mpirun -np 5 on a 2-core machine: alone, so that the kill tests' timing holds.
  set_tests_properties(scale_out.mpi PROPERTIES LABELS "scale_out;mpi" TIMEOUT 180 RUN_SERIAL ON)
endif()

# The suite's archive (harness/archive.h): trials re-run and required bit-identical to the
# archived ones, every (instance, algorithm) cell of the quick scale once, and 24 trials of the
# full scale that hold every instance and every algorithm. A change that alters results fails it until the archive is
# refreshed in the same commit (make archive; docs/where-it-stands.md).
if(TRAJBENCH_PLAIN_TREE)
  foreach(scale quick full)
    if(EXISTS ${PROJECT_SOURCE_DIR}/experiments/archive/trajbench-v1@${scale}/archive.json)
      set(every_cell "")
      if(scale STREQUAL "quick")
        set(every_cell --every-cell)
      endif()
      add_test(NAME archive_check.${scale}
               COMMAND $<TARGET_FILE:trajbench> archive check
                       ${PROJECT_SOURCE_DIR}/experiments/archive/trajbench-v1@${scale} ${every_cell})
      set_tests_properties(archive_check.${scale} PROPERTIES TIMEOUT 120 LABELS archive)
    endif()
  endforeach()
endif()

# A user's algorithms on the suite reported among the archived ones (tests/apps/archive_test.sh):
# examples/my-algorithm's es11 plugin, two external clients, and the refusals.
trajbench_add_plugin(test_plugin_es11 SOURCES ${PROJECT_SOURCE_DIR}/examples/my-algorithm/plugin.cc
                                              ${PROJECT_SOURCE_DIR}/examples/my-algorithm/es11.cc)
set_target_properties(test_plugin_es11 PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                                  ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_dependencies(trajbench_tests test_plugin_es11)
if(TRAJBENCH_BUILD_BENCHMARKS)  # bench/ builds the external client
  add_test(NAME archive_report
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/archive_test.sh $<TARGET_FILE:trajbench>
                   ${CMAKE_CURRENT_BINARY_DIR}/plugins/test_plugin_es11.so
                   $<TARGET_FILE:trajbench_external_client> ${PROJECT_SOURCE_DIR})
  set_tests_properties(archive_report PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS archive)
endif()
