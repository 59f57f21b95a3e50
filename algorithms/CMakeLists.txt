trajbench_library(algorithms
  SOURCES src/budget.cc src/external.cc src/ga.cc src/gwo.cc src/nlopt_baselines.cc src/population.cc
          src/pso.cc src/random_search.cc src/register.cc src/staged.cc
  DEPENDS trajbench::core NLopt::nlopt)
