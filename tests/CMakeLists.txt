find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary; one test file per source file, in the folder of the library it tests.
add_executable(trajbench_tests
  core/algorithm_test.cc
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
  problems/reference_cost_test.cc
  problems/segment_cells_test.cc
  problems/benchmark_functions_test.cc
  problems/trajectory_problem_test.cc
  algorithms/conformance_test.cc
  algorithms/external_test.cc
  algorithms/ga_test.cc
  algorithms/gwo_test.cc
  algorithms/nlopt_baselines_test.cc
  algorithms/pagmo_peers_test.cc
  algorithms/population_test.cc
  algorithms/pso_test.cc
  algorithms/random_search_test.cc
  algorithms/staged_test.cc
  harness/progress_test.cc
  harness/runner_test.cc
  harness/task_export_test.cc
  harness/spec_test.cc
  harness/paper_test.cc
  results/anytime_test.cc
  results/compare_test.cc
  results/ioh_export_test.cc
  results/statistics_test.cc
  results/report_test.cc
  results/result_folder_test.cc
  results/trial_record_test.cc
)
target_link_libraries(trajbench_tests PRIVATE trajbench::harness trajbench::results
                                              GTest::gtest GTest::gtest_main)
# Tests of a library's private classes include them by path: "algorithms/src/grey_wolf.h".
target_include_directories(trajbench_tests PRIVATE ${PROJECT_SOURCE_DIR})

# The reference optima (issue #10): the solver and the committed references, in a binary of
# their own so that `ctest -R reference` runs them alone (they build the tasks' workspaces).
add_executable(trajbench_reference_tests
  problems/committed_reference_test.cc
  reference/bracket_test.cc
  reference/solve2d_test.cc
  reference/solve3d_test.cc
)
target_link_libraries(trajbench_reference_tests PRIVATE trajbench::reference trajbench::problems
                                                        GTest::gtest GTest::gtest_main)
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

# The command line: exit codes and messages (tests/apps/cli_test.sh).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:trajbench>)

# report --figures (tests/apps/figures_test.sh); skipped (77) without a matplotlib interpreter.
add_test(NAME figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/figures_test.sh
                              $<TARGET_FILE:trajbench> ${PROJECT_SOURCE_DIR}/scripts/find_python.sh)
set_tests_properties(figures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The anytime analysis against numpy (tests/results/anytime_check.sh); skipped (77) without numpy.
add_test(NAME anytime_numpy COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results/anytime_check.sh
                                    $<TARGET_FILE:trajbench> ${PROJECT_SOURCE_DIR}/scripts/find_python.sh
                                    ${PROJECT_SOURCE_DIR})
set_tests_properties(anytime_numpy PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# A user's project against the installed package: install, then configure and build
# tests/consumer with find_package(trajbench). Slow (a second CMake run), so it can be skipped.
option(TRAJBENCH_TEST_INSTALL "Test find_package(trajbench) from an install" ON)
if(TRAJBENCH_TEST_INSTALL)
  add_test(NAME install_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_COMMAND})
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif()

# scripts/compare_benchmarks.py on synthetic Google Benchmark JSON files.
add_test(NAME compare_benchmarks
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/compare_benchmarks_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/compare_benchmarks.py)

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
