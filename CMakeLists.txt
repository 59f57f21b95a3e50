cmake_minimum_required(VERSION 3.25)
project(trajbench VERSION 0.2.0 DESCRIPTION "Benchmarking optimisers on robot trajectory planning"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRAJBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRAJBENCH_BUILD_BENCHMARKS "Build the Google Benchmark program" ON)
option(TRAJBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRAJBENCH_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; `make fuzz`)" OFF)
option(TRAJBENCH_TSAN "Build with ThreadSanitizer (clang and libomp; `make tsan`)" OFF)
option(TRAJBENCH_BUILD_PYTHON
       "Build the Python package (on when pybind11 and a python3 with numpy are found)" ON)
option(TRAJBENCH_CCACHE "Compile through ccache when it is installed" ON)

# Rebuilds of several checkouts (worktrees, CI's fresh clone) share one compiler cache: paths
# under the source folder are hashed relative to the build folder (CCACHE_BASEDIR), and the
# build folder itself is left out of the hash (CCACHE_NOHASHDIR, else -g builds never hit from
# another checkout), whatever the user's ccache configuration says.
set(TRAJBENCH_COMPILER_CACHE "")  # the ccache in use, for the install test's own build
if(TRAJBENCH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(TRAJBENCH_CCACHE_PROGRAM ccache)
  if(TRAJBENCH_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
        CCACHE_NOHASHDIR=true ${TRAJBENCH_CCACHE_PROGRAM})
    set(TRAJBENCH_COMPILER_CACHE ${TRAJBENCH_CCACHE_PROGRAM})
  endif()
endif()

include(GNUInstallDirs)
include(cmake/TrajbenchHelpers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math distributions
find_package(Pagmo 2.18 REQUIRED)  # the pagmo2 peers (algorithms/src/pagmo_*.cc)
find_package(ompl 1.5 REQUIRED)  # the sampling-based planners (algorithms/src/ompl/)
find_package(ZLIB REQUIRED)  # gzip'd trials.jsonl of the archive (results/src/trial_record.cc)
# `mpirun -np N trajbench run` (harness/src/mpi_runner.cc, the library trajbench::mpi). On when
# an MPI is found (Debian: libopenmpi-dev); OFF builds without any MPI header or library.
find_package(MPI QUIET COMPONENTS CXX)  # the C API, called from C++
option(TRAJBENCH_MPI "Run experiments across MPI ranks (mpirun); on when MPI is found" ${MPI_CXX_FOUND})
if(TRAJBENCH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "TRAJBENCH_MPI=ON but no MPI was found: apt-get install libopenmpi-dev "
                      "openmpi-bin (scripts/setup.sh), or configure with -DTRAJBENCH_MPI=OFF")
endif()

# Under ASan, Eigen assumes malloc is not 16-byte aligned and switches to its hand-made aligned
# allocator, while libpagmo (built without ASan) uses plain malloc: pagmo::cmaes's inline
# destructor, compiled here, would then free pagmo's vectors with the wrong function. ASan's
# malloc is 16-byte aligned on x86-64, so tell Eigen, and both sides agree.
set(TRAJBENCH_ASAN_EIGEN_FIX -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
# AddressSanitizer and UndefinedBehaviorSanitizer, as `make sanitize` and the fuzz build use them.
set(TRAJBENCH_ASAN_UBSAN_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                               -fno-sanitize-recover=undefined ${TRAJBENCH_ASAN_EIGEN_FIX})
if(TRAJBENCH_SANITIZE)
  trajbench_instrument(COMPILE ${TRAJBENCH_ASAN_UBSAN_FLAGS} LINK -fsanitize=address,undefined)
endif()
if(TRAJBENCH_FUZZ)
  trajbench_instrument(CLANG_FOR "TRAJBENCH_FUZZ needs clang (libFuzzer)"
                       COMPILE -fsanitize=fuzzer-no-link ${TRAJBENCH_ASAN_UBSAN_FLAGS}
                       LINK -fsanitize=address,undefined)
endif()
if(TRAJBENCH_TSAN)
  trajbench_instrument(CLANG_FOR "TRAJBENCH_TSAN needs clang with LLVM's libomp"
                       COMPILE -fsanitize=thread -fno-omit-frame-pointer LINK -fsanitize=thread)
endif()

add_subdirectory(core)
add_subdirectory(problems)
add_subdirectory(reference)
add_subdirectory(algorithms)
add_subdirectory(harness)
add_subdirectory(results)
add_subdirectory(cli)
add_subdirectory(apps)
set(TRAJBENCH_PYTHON_ENABLED OFF)
if(TRAJBENCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(TRAJBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(testing)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRAJBENCH_BUILD_TESTS OR TRAJBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TRAJBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The exported package: find_package(trajbench) gives trajbench::core, ::problems, ...
include(CMakePackageConfigHelpers)
install(EXPORT trajbenchTargets NAMESPACE trajbench::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajbench)
install(EXPORT trajbenchMpiTargets NAMESPACE trajbench::  # trajbench::mpi, on request
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajbench)
if(TRAJBENCH_BUILD_TESTS)  # the conformance kit, trajbench::testing
  install(EXPORT trajbenchTestingTargets NAMESPACE trajbench::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajbench)
endif()
configure_package_config_file(cmake/trajbenchConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/trajbenchConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajbench)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/trajbenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/trajbenchConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/trajbenchConfigVersion.cmake
              cmake/TrajbenchPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajbench)
