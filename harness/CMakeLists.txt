trajbench_library(harness
  SOURCES src/experiment.cc src/registries.cc
  DEPENDS trajbench::core trajbench::problems trajbench::algorithms)
