# A user's own project: adds a problem and an algorithm out of tree, against the installed
# trajbench package, and runs one trial.
cmake_minimum_required(VERSION 3.25)
project(trajbench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(trajbench REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE trajbench::harness)
