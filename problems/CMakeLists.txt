trajbench_library(problems
  SOURCES src/cell_grid.cc src/clearance.cc src/committed_reference.cc src/delta_robot.cc
          src/delta_tasks.cc src/delta_workspace.cc src/export.cc src/maze.cc
          src/reference_cost.cc src/register.cc src/benchmark_functions.cc src/trajectory_problem.cc
  DEPENDS trajbench::core)

# The committed references (docs/references.md) travel inside the library, so that a task knows its
# best_known_value without a source tree and without depending on reference/. Adding or
# editing a file in problems/references/ re-runs CMake.
file(GLOB_RECURSE reference_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/references/*.json)
list(SORT reference_files)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${reference_files})
set(ENTRIES "")
foreach(path ${reference_files})
  file(READ ${path} text)
  if(text MATCHES "\\)trajbench_ref\"")
    message(FATAL_ERROR "${path} holds the raw string's delimiter")
  endif()
  file(RELATIVE_PATH source ${PROJECT_SOURCE_DIR} ${path})
  string(APPEND ENTRIES "    std::pair{\"${source}\", R\"trajbench_ref(${text})trajbench_ref\"},\n")
endforeach()
if(ENTRIES STREQUAL "")
  set(ENTRIES "    std::pair{\"\", \"{}\"},")
endif()
configure_file(src/committed_reference_files.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/committed_reference_files.h @ONLY)
target_include_directories(trajbench_problems PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
