trajbench_library(algorithms
  SOURCES src/external.cc src/ga.cc src/gwo.cc src/nlopt_baselines.cc src/population.cc
          src/pagmo_de.cc src/pagmo_es.cc src/pagmo_ga.cc src/pagmo_local.cc src/pagmo_peers.cc
          src/pagmo_swarm.cc src/pso.cc src/random_search.cc src/register.cc src/staged.cc
  DEPENDS trajbench::core NLopt::nlopt)
# Private: pagmo's headers and Boost definitions stay inside this library (no rebuild of its
# dependents' flags); a static library still passes the link on.
target_link_libraries(trajbench_algorithms PRIVATE Pagmo::pagmo)
