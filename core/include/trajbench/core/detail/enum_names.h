#pragma once

// One table per enum, {value, name} pairs, gives both directions of its text form and the list
// of valid names for an error message, so the three never disagree.

#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace trajbench::detail {

// The name of `value` in `names`, or `unknown` when the table lacks it.
template <typename Table, typename Enum>
constexpr std::string_view NameOf(const Table& names, Enum value,
                                  std::string_view unknown = "unknown") {
  for (const auto& [entry, name] : names) {
    if (entry == value) return name;
  }
  return unknown;
}

// The value named `text`, or nothing.
template <typename Table>
constexpr auto ValueOf(const Table& names, std::string_view text)
    -> std::optional<std::remove_cvref_t<decltype(std::begin(names)->first)>> {
  for (const auto& [entry, name] : names) {
    if (name == text) return entry;
  }
  return std::nullopt;
}

// "a, b, c": the valid names, in table order.
template <typename Table>
std::string NameList(const Table& names) {
  std::string list;
  for (const auto& [entry, name] : names) {
    if (!list.empty()) list += ", ";
    list += name;
  }
  return list;
}

}  // namespace trajbench::detail
