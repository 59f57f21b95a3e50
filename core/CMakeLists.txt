execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE TRAJBENCH_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT TRAJBENCH_GIT_COMMIT)
  set(TRAJBENCH_GIT_COMMIT "unknown")
endif()
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/trajbench/core/version.h @ONLY)

trajbench_library(core
  SOURCES src/algorithm.cc src/child_process.cc src/evaluator.cc src/json.cc src/options.cc
          src/parse.cc src/problem.cc src/rng.cc
  DEPENDS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
target_include_directories(trajbench_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/trajbench/core/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/trajbench/core)
