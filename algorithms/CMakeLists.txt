trajbench_library(algorithms
  SOURCES src/random_search.cc src/register.cc
  DEPENDS trajbench::core)
