#include "trajbench/core/json.h"

#include <fmt/format.h>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

// Thrown from the parser callback; caught in ParseJson, so nlohmann sees a plain exception.
struct TooDeep {};

// nlohmann's messages start with "[json.exception.parse_error.101] ": drop that.
std::string WithoutTag(const char* what) {
  std::string text = what;
  if (text.starts_with("[json.exception.")) {
    const auto end = text.find("] ");
    if (end != std::string::npos) text.erase(0, end + 2);
  }
  return text;
}

void Excerpt(const nlohmann::json& value, int depth, std::string& out, std::size_t limit) {
  if (out.size() > limit) return;
  if (!value.is_structured()) {
    out += value.dump();
    return;
  }
  const bool array = value.is_array();
  out += array ? '[' : '{';
  if (depth >= 3 && !value.empty()) {
    out += "...";
  } else {
    bool first = true;
    for (auto it = value.begin(); it != value.end() && out.size() <= limit; ++it) {
      if (!first) out += ", ";
      first = false;
      if (!array) out += nlohmann::json(it.key()).dump() + ": ";
      Excerpt(*it, depth + 1, out, limit);
    }
  }
  out += array ? ']' : '}';
}

}  // namespace

nlohmann::json ParseJson(std::string_view text, std::string_view source) {
  // The callback sees each array or object as it opens, at the depth of its parent (the
  // outermost at 0), before anything inside it is read.
  const nlohmann::json::parser_callback_t limit_depth =
      [](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
        if ((event == nlohmann::json::parse_event_t::object_start ||
             event == nlohmann::json::parse_event_t::array_start) &&
            depth >= kMaxJsonDepth)
          throw TooDeep{};
        return true;
      };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), limit_depth);
  } catch (const TooDeep&) {
    throw InputError(fmt::format("{}: nested deeper than {} levels", source, kMaxJsonDepth));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", source, WithoutTag(e.what())));
  }
}

std::string JsonExcerpt(const nlohmann::json& value, std::size_t max_chars) {
  std::string out;
  Excerpt(value, 0, out, max_chars);
  if (out.size() > max_chars) out = out.substr(0, max_chars) + "...";
  return out;
}

bool IsValidUtf8(std::string_view text) {
  try {
    (void)nlohmann::json(std::string(text)).dump();  // the writer's own check (type_error 316)
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

}  // namespace trajbench
