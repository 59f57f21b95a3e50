trajbench_library(results
  SOURCES src/summary.cc src/trial_record.cc
  DEPENDS trajbench::core)
