// results/src/format.h: the one way the result files and reports write numbers.
#include "format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace trajbench::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");

TEST(Number, SevenDigitsForPeopleAndADashForNaN) {
  EXPECT_EQ(Number(159.35853624), "159.3585");
  EXPECT_EQ(Number(kInf), "inf");
  EXPECT_EQ(Number(-kInf), "-inf");
  EXPECT_EQ(Number(kNaN), "-");
  EXPECT_EQ(ShortNumber(1234567.0), "1.235e+06");
  EXPECT_EQ(ShortNumber(kNaN), "-");
}

TEST(CsvNumber, RoundTripsAndKeepsNanForMachines) {
  EXPECT_EQ(CsvNumber(0.1), "0.1");
  EXPECT_EQ(std::stod(CsvNumber(159.35853624016)), 159.35853624016);
  EXPECT_EQ(CsvNumber(kInf), "inf");
  EXPECT_EQ(CsvNumber(kNaN), "nan");
}

TEST(Probability, FourDecimalsOrAnExponent) {
  EXPECT_EQ(Probability(0.04321), "0.0432");
  EXPECT_EQ(Probability(3.96e-5), "4.0e-05");
}

TEST(CsvField, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(CsvField("GA"), "GA");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"x\""), "\"say \"\"x\"\"\"");
}

TEST(JsonNumber, InfinityIsNullAndNullReadsBackAsInfinity) {
  EXPECT_TRUE(JsonNumber(kInf).is_null());
  EXPECT_TRUE(JsonNumber(kNaN).is_null());
  EXPECT_EQ(JsonNumber(2.5), nlohmann::json(2.5));
  EXPECT_EQ(NumberFromJson(nullptr), kInf);
  EXPECT_EQ(NumberFromJson(nlohmann::json(2.5)), 2.5);
}

}  // namespace
}  // namespace trajbench::detail
