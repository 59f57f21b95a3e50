trajbench_library(reference
  SOURCES src/bracket.cc src/clock.cc src/geodesic3d.cc src/reference_file.cc src/solve.cc src/solve2d.cc
    src/solve3d.cc
  DEPENDS trajbench::problems trajbench::core OpenMP::OpenMP_CXX)
