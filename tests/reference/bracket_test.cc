// reference/src/bracket.cc: the relative gap of a bracket LB <= F'* <= UB.
#include "trajbench/reference/bracket.h"

#include <gtest/gtest.h>

#include <limits>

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

}  // namespace
}  // namespace trajbench
