# Your algorithm against the installed trajbench:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/trajbench/is/installed
cmake_minimum_required(VERSION 3.25)
project(my_algorithm LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

# Finds trajbench's own dependencies too (Eigen, fmt, nlohmann_json, NLopt, Boost, OpenMP,
# pagmo, CLI11): their -dev packages must be installed (scripts/setup.sh). GoogleTest is needed
# only for trajbench::testing.
find_package(trajbench 0.2 REQUIRED)
find_package(GTest REQUIRED)

# 1. The plugin, for the installed program: trajbench --plugin build/es11_plugin.so run ...
trajbench_add_plugin(es11_plugin SOURCES plugin.cc es11.cc)

# 2. Your own program: the whole stock command line with es11 registered.
add_executable(my-trajbench main.cc es11.cc)
target_link_libraries(my-trajbench PRIVATE trajbench::cli)

# 3. The conformance suite over es11.
enable_testing()
add_executable(es11_test es11_test.cc es11.cc)
target_link_libraries(es11_test PRIVATE trajbench::testing trajbench::harness GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(es11_test)
