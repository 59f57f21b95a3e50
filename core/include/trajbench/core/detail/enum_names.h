#pragma once

// One table per enum gives both directions of its text form and the list of valid names for an
// error message, so the three never disagree. The table holds the names in the order the enum
// declares its values (every enum here numbers them 0, 1, 2, ... by declaration; its tests pin
// each value's name), one initializer per enum:
//
//   constexpr auto kModeNames = detail::EnumNames<CompareMode>("auto", "exact", "statistical");

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace trajbench::detail {

template <typename Enum, std::size_t N>
class EnumNameTable {
 public:
  constexpr explicit EnumNameTable(std::array<std::string_view, N> names) : names_(names) {}

  // The name of `value`, or `unknown` when the table lacks it.
  constexpr std::string_view NameOf(Enum value, std::string_view unknown = "unknown") const {
    const auto i = static_cast<std::size_t>(value);
    return i < N ? names_[i] : unknown;
  }

  // The value named `text`, or nothing.
  constexpr std::optional<Enum> ValueOf(std::string_view text) const {
    for (std::size_t i = 0; i < N; ++i) {
      if (names_[i] == text) return static_cast<Enum>(i);
    }
    return std::nullopt;
  }

  // "a, b, c": the valid names, in the enum's order.
  std::string NameList() const {
    std::string list;
    for (const std::string_view name : names_) {
      if (!list.empty()) list += ", ";
      list += name;
    }
    return list;
  }

 private:
  std::array<std::string_view, N> names_;
};

// The table of `names`, the first for the enum's value 0.
template <typename Enum, typename... Names>
constexpr EnumNameTable<Enum, sizeof...(Names)> EnumNames(const Names&... names) {
  return EnumNameTable<Enum, sizeof...(Names)>({std::string_view(names)...});
}

}  // namespace trajbench::detail
