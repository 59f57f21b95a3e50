#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "trajbench/core/error.h"

// Strict number parsing, shared by every reader of user input (spec fields, options in JSON and
// in k=v text, CLI flags, result records). A number is taken only when it means exactly what it
// says: no wrap-around, no hexadecimal, no fraction where an integer is expected, no NaN or
// infinity where a finite value is expected. Errors quote the value as it was given.
namespace trajbench {

// Integral reals ("1e3", "1000.0") are taken as integers only up to 2^53, below which a double
// holds every integer exactly.
inline constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53

namespace detail {
std::optional<std::int64_t> ParseSigned(std::string_view text);
std::optional<std::uint64_t> ParseUnsigned(std::string_view text);
std::optional<std::int64_t> JsonSigned(const nlohmann::json& value);
std::optional<std::uint64_t> JsonUnsigned(const nlohmann::json& value);
// `value` as an Int when there is one and it fits.
template <typename Int, typename Wide>
std::optional<Int> Narrow(const std::optional<Wide>& value) {
  if (!value || !std::in_range<Int>(*value)) return {};
  return static_cast<Int>(*value);
}
}  // namespace detail

// The text with spaces and tabs at both ends removed.
std::string TrimSpaces(std::string_view text);

// A finite decimal real ("0.5", "-1e-3"); nothing for "nan", "inf", "1e400", "0x1p3", "", or a
// number with a space either side (" 0.5"): the text is the number, as in JSON.
std::optional<double> ParseFiniteReal(std::string_view text);

// The items of a list of numbers as given in text, "1,2,3", "1;2;3" or "[1, 2, 3]", each
// trimmed (not yet parsed, so that an error can quote the item); none for "" or "[]". One
// form for list options (`k=1,2,3`) and list flags (`--x 1,2,3`).
std::vector<std::string> SplitListText(std::string_view text);

// A decimal integer that fits in Int ("-12", "1e3"); nothing for "0x10", "2.5", "4294967297"
// as an int, "-1" as unsigned, "", " 5".
template <typename Int>
std::optional<Int> ParseInteger(std::string_view text) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>);
  if constexpr (std::is_signed_v<Int>) {
    return detail::Narrow<Int>(detail::ParseSigned(text));
  } else {
    return detail::Narrow<Int>(detail::ParseUnsigned(text));
  }
}

// A JSON number that is an integer fitting in Int (an integral real up to 2^53 counts).
template <typename Int>
std::optional<Int> JsonInteger(const nlohmann::json& value) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>);
  if constexpr (std::is_signed_v<Int>) {
    return detail::Narrow<Int>(detail::JsonSigned(value));
  } else {
    return detail::Narrow<Int>(detail::JsonUnsigned(value));
  }
}

// A JSON number that is finite (every parsed one is; a built value may hold NaN).
std::optional<double> JsonFiniteReal(const nlohmann::json& value);

// "an integer in [-2147483648, 2147483647]", "an integer >= 0" for unsigned 64-bit: the rule
// of Int, written so that a message never prints a 20-digit bound it need not.
template <typename Int>
std::string IntegerRangeText() {
  if constexpr (std::is_unsigned_v<Int> && sizeof(Int) == 8) {
    return "an integer in [0, 2^64 - 1]";
  } else if constexpr (sizeof(Int) == 8) {
    return "an integer in [-2^63, 2^63 - 1]";
  } else if constexpr (std::is_unsigned_v<Int>) {
    return fmt::format("an integer in [0, {}]", std::numeric_limits<Int>::max());
  } else {
    return fmt::format("an integer in [{}, {}]", std::numeric_limits<Int>::min(),
                       std::numeric_limits<Int>::max());
  }
}

// The throwing forms, for readers whose error is "WHAT = "TEXT": must be ...".
template <typename Int>
Int ParseIntegerOrThrow(std::string_view text, std::string_view what) {
  if (const auto value = ParseInteger<Int>(text)) return *value;
  throw InputError(fmt::format("{} = \"{}\": must be {}", what, text, IntegerRangeText<Int>()));
}
double ParseFiniteRealOrThrow(std::string_view text, std::string_view what);

}  // namespace trajbench
