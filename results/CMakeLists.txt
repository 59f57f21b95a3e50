trajbench_library(results
  SOURCES src/summary.cc
  DEPENDS trajbench::core)
