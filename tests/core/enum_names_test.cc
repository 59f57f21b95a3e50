#include "trajbench/core/detail/enum_names.h"

#include <gtest/gtest.h>

#include <string_view>

namespace trajbench::detail {
namespace {

enum class Colour { kRed, kGreen, kBlue };

// Blue has no name: a table shorter than its enum.
constexpr auto kColourNames = EnumNames<Colour>("red", "green");

TEST(EnumNames, NameOfFindsTheNameOrSaysUnknown) {
  EXPECT_EQ(kColourNames.NameOf(Colour::kRed), "red");
  EXPECT_EQ(kColourNames.NameOf(Colour::kGreen), "green");
  EXPECT_EQ(kColourNames.NameOf(Colour::kBlue), "unknown");
  EXPECT_EQ(kColourNames.NameOf(Colour::kBlue, "?"), "?");
  EXPECT_EQ(kColourNames.NameOf(static_cast<Colour>(-1)), "unknown");
  static_assert(kColourNames.NameOf(Colour::kGreen) == "green");
}

TEST(EnumNames, ValueOfIsTheInverseAndRefusesOtherText) {
  EXPECT_EQ(kColourNames.ValueOf("red"), Colour::kRed);
  EXPECT_EQ(kColourNames.ValueOf("green"), Colour::kGreen);
  EXPECT_FALSE(kColourNames.ValueOf("blue").has_value());
  EXPECT_FALSE(kColourNames.ValueOf("Red").has_value());
  EXPECT_FALSE(kColourNames.ValueOf("").has_value());
  static_assert(kColourNames.ValueOf("green") == Colour::kGreen);
}

TEST(EnumNames, NameListIsInTheEnumsOrder) {
  EXPECT_EQ(kColourNames.NameList(), "red, green");
  constexpr auto one = EnumNames<Colour>("red");
  EXPECT_EQ(one.NameList(), "red");
  EXPECT_EQ(one.ValueOf("red"), Colour::kRed);
}

}  // namespace
}  // namespace trajbench::detail
