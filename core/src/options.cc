#include "trajbench/core/options.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/parse.h"

namespace trajbench {
namespace {

std::string Trim(std::string_view s) { return TrimSpaces(s); }

bool IsDecimalInteger(std::string_view text) {
  const std::string t(text);
  const std::size_t first = !t.empty() && t[0] == '-' ? 1 : 0;
  return t.size() > first && t.find_first_not_of("0123456789", first) == std::string::npos;
}

std::string FormatReal(double v) { return fmt::format("{}", v); }

struct TypeName {
  std::string operator()(int*) const { return "int"; }
  std::string operator()(std::int64_t*) const { return "int"; }
  std::string operator()(double*) const { return "real"; }
  std::string operator()(bool*) const { return "bool"; }
  std::string operator()(std::string*) const { return "string"; }
  std::string operator()(std::vector<double>*) const { return "list"; }
};

struct ValueText {
  std::string operator()(int* f) const { return std::to_string(*f); }
  std::string operator()(std::int64_t* f) const { return std::to_string(*f); }
  std::string operator()(double* f) const { return FormatReal(*f); }
  std::string operator()(bool* f) const { return *f ? "true" : "false"; }
  std::string operator()(std::string* f) const { return *f; }
  std::string operator()(std::vector<double>* f) const {
    std::vector<std::string> items;
    for (double v : *f) items.push_back(FormatReal(v));
    return fmt::format("[{}]", fmt::join(items, ", "));
  }
};

}  // namespace

std::string Rule::Describe() const {
  if (!choices.empty()) return fmt::format("must be one of {{{}}}", fmt::join(choices, ", "));
  if (size) return fmt::format("must have {} values", *size);
  if (min && max) {
    return fmt::format("must be in {}{}, {}{}", min_exclusive ? "(" : "[", FormatReal(*min),
                       FormatReal(*max), max_exclusive ? ")" : "]");
  }
  if (min) return fmt::format("must be {} {}", min_exclusive ? ">" : ">=", FormatReal(*min));
  if (max) return fmt::format("must be {} {}", max_exclusive ? "<" : "<=", FormatReal(*max));
  return "";
}

OptionList& OptionList::AddField(std::string name, Field field, std::string description,
                                 Rule rule) {
  for (const auto& entry : entries_) {
    if (entry.name == name) throw std::logic_error("option defined twice: " + owner_ + "." + name);
  }
  entries_.push_back({std::move(name), field, std::move(description), std::move(rule)});
  return *this;
}

OptionList& OptionList::AddCheck(std::function<std::optional<std::string>()> check) {
  checks_.push_back(std::move(check));
  return *this;
}

const OptionList::Entry& OptionList::Find(const std::string& name) const {
  for (const auto& entry : entries_) {
    if (entry.name == name) return entry;
  }
  std::vector<std::string> names;
  for (const auto& entry : entries_) names.push_back(entry.name);
  throw InputError(
      fmt::format("unknown option '{}' for '{}'; valid options: {}", name, owner_,
                  names.empty() ? "(none)" : fmt::format("{}", fmt::join(names, ", "))));
}

void OptionList::Set(const std::string& name, const nlohmann::json& value) {
  if (value.is_string()) return SetFromText(name, value.get<std::string>());
  const Entry& entry = Find(name);
  const auto fail = [&](std::string_view expected) {
    throw InputError(
        fmt::format("{}.{} = {}: must be {}", owner_, name, JsonExcerpt(value), expected));
  };
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (!value.is_boolean()) fail("true or false");
          *field = value.get<bool>();
        } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
          const auto parsed = JsonInteger<T>(value);
          if (!parsed) fail(value.is_number_integer() ? IntegerRangeText<T>() : "an integer");
          *field = *parsed;
        } else if constexpr (std::is_same_v<T, double>) {
          const auto parsed = JsonFiniteReal(value);
          if (!parsed) fail("a finite number");
          *field = *parsed;
        } else if constexpr (std::is_same_v<T, std::string>) {
          fail("a string");
        } else {
          if (!value.is_array()) fail("a list of finite numbers");
          std::vector<double> items;
          for (const auto& item : value) {
            const auto parsed = JsonFiniteReal(item);
            if (!parsed) fail("a list of finite numbers");
            items.push_back(*parsed);
          }
          *field = std::move(items);
        }
      },
      entry.field);
  Check(entry);
}

void OptionList::SetFromText(const std::string& name, const std::string& text) {
  const Entry& entry = Find(name);
  const auto fail = [&](std::string_view expected) {
    throw InputError(fmt::format("{}.{} = \"{}\": must be {}", owner_, name, text, expected));
  };
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, bool>) {
          const std::string& t = text;
          if (t == "true" || t == "1" || t == "yes" || t == "on") {
            *field = true;
          } else if (t == "false" || t == "0" || t == "no" || t == "off") {
            *field = false;
          } else {
            fail("true or false");
          }
        } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
          const auto parsed = ParseInteger<T>(text);
          // An integer too large for the field says the range; anything else "an integer".
          if (!parsed) fail(IsDecimalInteger(text) ? IntegerRangeText<T>() : "an integer");
          *field = *parsed;
        } else if constexpr (std::is_same_v<T, double>) {
          const auto parsed = ParseFiniteReal(text);
          if (!parsed) fail("a finite number");
          *field = *parsed;
        } else if constexpr (std::is_same_v<T, std::string>) {
          *field = text;
        } else {
          std::vector<double> items;
          for (const std::string& item : SplitListText(text)) {
            const auto parsed = ParseFiniteReal(item);
            if (!parsed) fail("a list of finite numbers");
            items.push_back(*parsed);
          }
          *field = std::move(items);
        }
      },
      entry.field);
  Check(entry);
}

void OptionList::SetAll(const nlohmann::json& values) {
  if (values.is_null()) return;
  if (!values.is_object()) {
    throw InputError(fmt::format("options of '{}' must be an object of name: value, got {}", owner_,
                                 JsonExcerpt(values)));
  }
  for (const auto& [name, value] : values.items()) Set(name, value);
}

void OptionList::Check(const Entry& entry) const {
  const Rule& rule = entry.rule;
  const auto fail = [&] {
    throw InputError(fmt::format("{}.{} = {}: {}", owner_, entry.name,
                                 std::visit(ValueText{}, entry.field), rule.Describe()));
  };
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, std::string>) {
          if (!rule.choices.empty() &&
              std::find(rule.choices.begin(), rule.choices.end(), *field) == rule.choices.end())
            fail();
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          if (rule.size && field->size() != *rule.size) fail();
          for (double v : *field) {
            if (!std::isfinite(v)) fail();
          }
        } else if constexpr (!std::is_same_v<T, bool>) {
          const double v = static_cast<double>(*field);
          if (!std::isfinite(v)) fail();
          if (rule.min && (rule.min_exclusive ? v <= *rule.min : v < *rule.min)) fail();
          if (rule.max && (rule.max_exclusive ? v >= *rule.max : v > *rule.max)) fail();
        }
      },
      entry.field);
}

void OptionList::Validate() const {
  for (const auto& entry : entries_) Check(entry);
  for (const auto& check : checks_) {
    if (auto error = check()) throw InputError(fmt::format("{}: {}", owner_, *error));
  }
}

std::vector<OptionInfo> OptionList::Describe() const {
  std::vector<OptionInfo> infos;
  for (const auto& entry : entries_) {
    infos.push_back({entry.name, std::visit(TypeName{}, entry.field),
                     std::visit(ValueText{}, entry.field), entry.description,
                     entry.rule.Describe()});
  }
  return infos;
}

nlohmann::json OptionList::ToJson() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& entry : entries_) {
    std::visit([&](auto* field) { out[entry.name] = *field; }, entry.field);
  }
  return out;
}

nlohmann::json ParseOptionText(const std::string& text) {
  nlohmann::json out = nlohmann::json::object();
  std::size_t start = 0;
  // Split on commas that start a new "name=": a list value may itself hold commas ("1,2,3").
  std::string pending_name, pending_value;
  const auto flush = [&] {
    if (pending_name.empty()) return;
    // The value as given: " 0.5" is refused where a number is due, as the flags refuse it.
    out[pending_name] = pending_value;
    pending_name.clear();
    pending_value.clear();
  };
  while (start <= text.size()) {
    const std::size_t end = text.find(',', start);
    const std::string piece = text.substr(start, end == std::string::npos ? end : end - start);
    const std::size_t eq = piece.find('=');
    if (eq != std::string::npos) {
      flush();
      pending_name = Trim(piece.substr(0, eq));
      // "population=5,population=6" is a mistake, not an override: the last would win silently.
      if (out.contains(pending_name)) {
        throw InputError(fmt::format("option '{}' given twice in '{}'", pending_name, text));
      }
      pending_value = piece.substr(eq + 1);
      if (pending_name.empty()) throw InputError("option without a name in '" + text + "'");
    } else if (!pending_name.empty()) {
      pending_value += "," + piece;
    } else if (!Trim(piece).empty()) {
      throw InputError("expected name=value, got '" + Trim(piece) + "' in '" + text + "'");
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  flush();
  return out;
}

}  // namespace trajbench
