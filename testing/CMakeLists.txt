# The conformance kit (trajbench::testing): the suite every built-in algorithm passes, for a
# user's own algorithms too (trajbench/testing/conformance.h). Installed beside the libraries;
# the package defines trajbench::testing when the consumer's find_package(GTest) succeeds.
trajbench_library(testing
  SOURCES src/conformance.cc
  DEPENDS trajbench::algorithms trajbench::problems trajbench::core GTest::gtest
  EXPORT trajbenchTestingTargets)
