trajbench_library(results
  SOURCES src/ioh_export.cc src/summary.cc src/trial_record.cc
  DEPENDS trajbench::core)
