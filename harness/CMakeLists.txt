trajbench_library(harness
  SOURCES src/paper.cc src/progress.cc src/registries.cc src/runner.cc src/spec.cc
          src/task_export.cc
  DEPENDS trajbench::core trajbench::problems trajbench::algorithms trajbench::results Threads::Threads)
