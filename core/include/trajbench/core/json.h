#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

// Every JSON input trajbench reads (specs, options, manifests, trial records) goes through
// ParseJson, which refuses nesting deeper than kMaxJsonDepth while parsing: no input can make
// a later recursive walk (a copy, a dump, a comparison) overflow the stack.
namespace trajbench {

// Arrays and objects inside one another, counting the outermost as level 1. The deepest real
// input (a trial record's options, a spec's per_problem overrides) uses 4.
inline constexpr int kMaxJsonDepth = 64;

// Parses `text`; InputError "SOURCE: not valid JSON: ..." for bad syntax or a number out of
// double's range (1e400), "SOURCE: nested deeper than 64 levels" for deep nesting.
nlohmann::json ParseJson(std::string_view text, std::string_view source);

// A JSON value for an error message: at most `max_chars` characters, never a walk deeper than
// a few levels, whatever the value holds.
// Whether `text` is valid UTF-8, as JSON needs every string to be.
bool IsValidUtf8(std::string_view text);

std::string JsonExcerpt(const nlohmann::json& value, std::size_t max_chars = 80);

}  // namespace trajbench
