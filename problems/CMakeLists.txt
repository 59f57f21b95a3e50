trajbench_library(problems
  SOURCES src/register.cc src/test_functions.cc
  DEPENDS trajbench::core)
