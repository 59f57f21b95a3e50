# The sampling-based planners, in a library of their own: OMPL's and Boost's headers are
# included by src/ompl/ompl_planners.cc alone, so no other file of the build compiles them.
trajbench_library(planners
  SOURCES src/planning.cc src/ompl/ompl_planners.cc
  DEPENDS trajbench::core)
target_include_directories(trajbench_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# libompl.so alone: OMPL's config also lists the Boost libraries it was built with, whose
# development links Debian's libompl-dev does not install; libompl.so names them itself.
list(GET OMPL_LIBRARIES 0 TRAJBENCH_OMPL_LIBRARY)
target_link_libraries(trajbench_planners PRIVATE ${TRAJBENCH_OMPL_LIBRARY})

trajbench_library(algorithms
  SOURCES src/external.cc src/ga.cc src/gwo.cc src/nlopt_baselines.cc src/population.cc
          src/pagmo_de.cc src/pagmo_es.cc src/pagmo_ga.cc src/pagmo_local.cc src/pagmo_peers.cc
          src/pagmo_swarm.cc src/pso.cc src/random_search.cc src/register.cc src/restart.cc
          src/staged.cc
  DEPENDS trajbench::core trajbench::planners NLopt::nlopt)
# Private: pagmo's headers and Boost definitions stay inside this library (no rebuild of its
# dependents' flags); a static library still passes the link on.
target_link_libraries(trajbench_algorithms PRIVATE Pagmo::pagmo)
# PSO's inner loop (ParticleSwarm::Step) ran 10 % slower whenever the linker happened to place
# its closing branch across a 64-byte line, which unrelated changes elsewhere did
# (measured with BM_AlgorithmOnSphere; docs/performance.md): GNU as keeps every branch of this file within a 32-byte block.
# Values do not change (padding only).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(src/pso.cc PROPERTIES COMPILE_OPTIONS
                              "-Wa,-mbranches-within-32B-boundaries")
endif()
