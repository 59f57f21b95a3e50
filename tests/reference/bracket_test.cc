// reference/src/bracket.cc: the relative gap of a bracket LB <= F'* <= UB.
#include "trajbench/reference/bracket.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "trajbench/reference/clock.h"

namespace trajbench {
namespace {

TEST(ReferenceBracket, RelativeGapIsUpperMinusLowerOverUpper) {
  ReferenceBracket b;
  EXPECT_EQ(b.relative_gap(), std::numeric_limits<double>::infinity());  // no UB known
  b.lower_bound = 99.0;
  b.upper_bound = 100.0;
  EXPECT_DOUBLE_EQ(b.relative_gap(), 0.01);
  b.lower_bound = 90.0;
  EXPECT_DOUBLE_EQ(b.relative_gap(), 0.1);
  b.lower_bound = 100.0;
  EXPECT_EQ(b.relative_gap(), 0.0);
}

// The solvers' time limits are CPU time: work advances the clock, sleeping does not.
TEST(CpuClock, CountsWorkNotWaiting) {
  const auto seconds = [](CpuClock::duration d) { return std::chrono::duration<double>(d).count(); };
  const CpuClock::time_point before_sleep = CpuClock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double slept = seconds(CpuClock::now() - before_sleep);
  EXPECT_GE(slept, 0.0);
  EXPECT_LT(slept, 0.15);
  const CpuClock::time_point before_work = CpuClock::now();
  volatile double sink = 0.0;
  while (seconds(CpuClock::now() - before_work) < 0.05) sink = sink + std::sqrt(sink + 1.0);
  EXPECT_GE(seconds(CpuClock::now() - before_work), 0.05);
}

}  // namespace
}  // namespace trajbench
