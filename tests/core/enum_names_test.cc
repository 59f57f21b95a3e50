#include "trajbench/core/detail/enum_names.h"

#include <gtest/gtest.h>

#include <array>
#include <string_view>
#include <utility>

namespace trajbench::detail {
namespace {

enum class Colour { kRed, kGreen, kBlue };

constexpr std::pair<Colour, std::string_view> kColourNames[] = {
    {Colour::kRed, "red"},
    {Colour::kGreen, "green"},
};

TEST(EnumNames, NameOfFindsTheNameOrSaysUnknown) {
  EXPECT_EQ(NameOf(kColourNames, Colour::kRed), "red");
  EXPECT_EQ(NameOf(kColourNames, Colour::kGreen), "green");
  EXPECT_EQ(NameOf(kColourNames, Colour::kBlue), "unknown");
  EXPECT_EQ(NameOf(kColourNames, Colour::kBlue, "?"), "?");
  static_assert(NameOf(kColourNames, Colour::kGreen) == "green");
}

TEST(EnumNames, ValueOfIsTheInverseAndRefusesOtherText) {
  for (const auto& [value, name] : kColourNames) EXPECT_EQ(ValueOf(kColourNames, name), value);
  EXPECT_FALSE(ValueOf(kColourNames, "blue").has_value());
  EXPECT_FALSE(ValueOf(kColourNames, "Red").has_value());
  EXPECT_FALSE(ValueOf(kColourNames, "").has_value());
}

TEST(EnumNames, NameListIsInTableOrderAndWorksOnStdArray) {
  EXPECT_EQ(NameList(kColourNames), "red, green");
  constexpr std::array<std::pair<Colour, std::string_view>, 1> one{{{Colour::kBlue, "blue"}}};
  EXPECT_EQ(NameList(one), "blue");
  EXPECT_EQ(ValueOf(one, "blue"), Colour::kBlue);
}

}  // namespace
}  // namespace trajbench::detail
