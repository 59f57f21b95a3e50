#include "trajbench/core/parse.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace trajbench {
namespace {

TEST(ParseInteger, TakesDecimalIntegersThatFit) {
  EXPECT_EQ(ParseInteger<int>("16"), 16);
  EXPECT_EQ(ParseInteger<int>("-12"), -12);
  EXPECT_EQ(ParseInteger<int>("2147483647"), 2147483647);
  EXPECT_EQ(ParseInteger<std::int64_t>("9223372036854775807"), INT64_MAX);
  EXPECT_EQ(ParseInteger<std::uint64_t>("18446744073709551615"), UINT64_MAX);
  EXPECT_EQ(ParseInteger<std::uint64_t>("-0"), 0u);
  // Integral reals up to 2^53, as JSON writers and people write them.
  EXPECT_EQ(ParseInteger<int>("1e3"), 1000);
  EXPECT_EQ(ParseInteger<std::int64_t>("1000.0"), 1000);
}

TEST(ParseInteger, RefusesWrapsHexFractionsAndJunk) {
  // The findings: 2147483648 read as -2147483648, 4294967297 as 1, -1 as 2^64 - 1,
  // 18446744073709551616 as 2^64 - 1, 0x10 as 16.
  EXPECT_FALSE(ParseInteger<int>("2147483648"));
  EXPECT_FALSE(ParseInteger<int>("4294967297"));
  EXPECT_FALSE(ParseInteger<std::uint64_t>("-1"));
  EXPECT_FALSE(ParseInteger<std::uint64_t>("18446744073709551616"));
  EXPECT_FALSE(ParseInteger<std::int64_t>("9223372036854775808"));
  EXPECT_FALSE(ParseInteger<int>("0x10"));
  EXPECT_FALSE(ParseInteger<int>("2.5"));
  EXPECT_FALSE(ParseInteger<int>("+3"));
  EXPECT_FALSE(ParseInteger<int>("1 2"));
  // The text is the number: a space either side is refused as "+3" is (`--seed ' 5'`).
  EXPECT_FALSE(ParseInteger<int>(" 5"));
  EXPECT_FALSE(ParseInteger<int>("5 "));
  EXPECT_FALSE(ParseInteger<std::uint64_t>("\t5"));
  EXPECT_FALSE(ParseInteger<int>(""));
  EXPECT_FALSE(ParseInteger<int>("nan"));
  EXPECT_FALSE(ParseInteger<std::int64_t>("1e300"));  // beyond 2^53: not exact as a double
  EXPECT_FALSE(ParseInteger<std::int64_t>("2^63"));
}

TEST(ParseFiniteReal, TakesDecimalRealsOnly) {
  EXPECT_EQ(ParseFiniteReal("0.25"), 0.25);
  EXPECT_EQ(ParseFiniteReal("-1e-3"), -1e-3);
  EXPECT_EQ(ParseFiniteReal("7"), 7.0);
  for (const char* bad :
       {"nan", "NaN", "inf", "-inf", "infinity", "1e400", "0x1p3", "", "1,5", "1.5x", " 0.5", "0.5 "}) {
    EXPECT_FALSE(ParseFiniteReal(bad)) << bad;
  }
}

TEST(JsonInteger, RefusesNumbersThatDoNotFit) {
  EXPECT_EQ(JsonInteger<int>(nlohmann::json(5)), 5);
  EXPECT_EQ(JsonInteger<int>(nlohmann::json(-5)), -5);
  EXPECT_EQ(JsonInteger<int>(nlohmann::json(1e3)), 1000);
  EXPECT_FALSE(JsonInteger<int>(nlohmann::json(4294967297ull)));  // "trials": 4294967297
  EXPECT_FALSE(JsonInteger<int>(nlohmann::json(4294967296ll)));   // "trial": 4294967296
  EXPECT_FALSE(JsonInteger<int>(nlohmann::json(2.5)));
  EXPECT_FALSE(JsonInteger<int>(nlohmann::json("5")));
  EXPECT_FALSE(JsonInteger<int>(nlohmann::json(true)));
  EXPECT_FALSE(JsonInteger<std::uint64_t>(nlohmann::json(-1)));
  EXPECT_FALSE(JsonInteger<std::int64_t>(nlohmann::json(UINT64_MAX)));
  EXPECT_EQ(JsonInteger<std::uint64_t>(nlohmann::json(UINT64_MAX)), UINT64_MAX);
  EXPECT_FALSE(JsonInteger<std::int64_t>(nlohmann::json(1e19)));
  EXPECT_FALSE(JsonFiniteReal(nlohmann::json(std::nan(""))));
  EXPECT_EQ(JsonFiniteReal(nlohmann::json(3)), 3.0);
}

TEST(ParseIntegerOrThrow, QuotesTheValueAsGivenWithAShortRule) {
  try {
    ParseIntegerOrThrow<std::uint64_t>("18446744073709551616", "--seed");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--seed = \"18446744073709551616\": must be an integer in [0, 2^64 - 1]");
  }
  EXPECT_THROW(ParseFiniteRealOrThrow("nan", "--x"), InputError);
  EXPECT_EQ(IntegerRangeText<int>(), "an integer in [-2147483648, 2147483647]");
}

TEST(SplitListText, TakesCommasSemicolonsAndBracketsAndTrimsEachItem) {
  using Items = std::vector<std::string>;
  EXPECT_EQ(SplitListText("1,2.5, -3"), (Items{"1", "2.5", "-3"}));
  EXPECT_EQ(SplitListText("1;2"), (Items{"1", "2"}));
  EXPECT_EQ(SplitListText(" [1, 2] "), (Items{"1", "2"}));
  EXPECT_EQ(SplitListText(""), Items{});
  EXPECT_EQ(SplitListText("[ ]"), Items{});
  // Empty items are kept, so that the caller can refuse them by name.
  EXPECT_EQ(SplitListText("1,,2"), (Items{"1", "", "2"}));
  EXPECT_EQ(SplitListText("1,"), (Items{"1", ""}));
}

}  // namespace
}  // namespace trajbench
