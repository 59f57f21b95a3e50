trajbench_library(results
  SOURCES src/statistics.cc src/summary.cc
  DEPENDS trajbench::core)
# Boost.Math distributions (normal, chi-squared, F, hypergeometric) in statistics.cc only.
target_link_libraries(trajbench_results PRIVATE Boost::headers)
