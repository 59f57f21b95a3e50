trajbench_library(reference
  SOURCES src/bracket.cc src/solve3d.cc
  DEPENDS trajbench::problems OpenMP::OpenMP_CXX)
