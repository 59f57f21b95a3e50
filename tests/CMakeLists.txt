find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary; one test file per source file, in the folder of the library it tests.
add_executable(trajbench_tests
  core/algorithm_test.cc
  core/evaluator_test.cc
  core/options_test.cc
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
  problems/test_functions_test.cc
  problems/trajectory_problem_test.cc
  reference/solve3d_test.cc
  algorithms/conformance_test.cc
  algorithms/ga_test.cc
  algorithms/gwo_test.cc
  algorithms/nlopt_baselines_test.cc
  algorithms/population_test.cc
  algorithms/pso_test.cc
  algorithms/random_search_test.cc
  algorithms/staged_test.cc
  harness/runner_test.cc
  harness/task_export_test.cc
  harness/spec_test.cc
  results/compare_test.cc
  results/ioh_export_test.cc
  results/statistics_test.cc
  results/report_test.cc
  results/trial_record_test.cc
)
target_link_libraries(trajbench_tests PRIVATE trajbench::harness trajbench::results trajbench::reference
                                              GTest::gtest GTest::gtest_main)
trajbench_warnings(trajbench_tests)
gtest_discover_tests(trajbench_tests DISCOVERY_TIMEOUT 60)

# The command line: exit codes and messages (tests/apps/cli_test.sh).
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:trajbench>)

# report --figures (tests/apps/figures_test.sh); skipped (77) without a matplotlib interpreter.
add_test(NAME figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/figures_test.sh
                              $<TARGET_FILE:trajbench> ${PROJECT_SOURCE_DIR}/scripts/find_python.sh)
set_tests_properties(figures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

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
