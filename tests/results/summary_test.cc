#include "trajbench/results/summary.h"

#include <gtest/gtest.h>

namespace trajbench {
namespace {

TEST(Summarize, SampleStatistics) {
  // python3 -c "import statistics as s; v=[3,1,4,1,5]; print(s.mean(v), s.stdev(v), s.median(v))"
  // 2.8 1.7888543819998317 3
  const CellSummary cell = Summarize("p", "a", {3, 1, 4, 1, 5}, 10, 0.5);
  EXPECT_EQ(cell.n, 5);
  EXPECT_DOUBLE_EQ(cell.mean, 2.8);
  EXPECT_DOUBLE_EQ(cell.stddev, 1.7888543819998317);
  EXPECT_EQ(cell.median, 3);
  EXPECT_EQ(cell.best, 1);
  EXPECT_EQ(cell.worst, 5);
  EXPECT_EQ(Summarize("p", "a", {1, 2, 3, 4}, 0, 0).median, 2.5);
  EXPECT_EQ(Summarize("p", "a", {7}, 0, 0).stddev, 0);
}

TEST(FormatSummaryTable, HasAHeaderAndARowPerCell) {
  const std::string table =
      FormatSummaryTable({Summarize("sphere", "random", {1, 2}, 100, 0.1),
                          Summarize("sphere", "pso", {0.5}, 100, 0.1)});
  EXPECT_NE(table.find("problem"), std::string::npos);
  EXPECT_NE(table.find("random"), std::string::npos);
  EXPECT_NE(table.find("pso"), std::string::npos);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3);
}

}  // namespace
}  // namespace trajbench
