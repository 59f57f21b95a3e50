#pragma once

// Numeric flags read by core's strict parsers (trajbench/core/parse.h), shown in --help as INT
// or FLOAT (CLI11 would say TEXT, the type it hands the parser). CLI11's own conversion
// takes hexadecimal ("0x10"), wraps "-1" into an unsigned 2^64 - 1, clamps 2^63 and lets NaN
// through a range check; these refuse all of that and quote the value as given.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <limits>
#include <optional>
#include <string>

#include "trajbench/core/parse.h"

namespace trajbench::cli {

// "--trials = "0x10": must be an integer >= 1", thrown while the command line is parsed, so
// that main() reports it as a usage error (exit 2).
template <typename Int>
Int ParseIntegerFlag(const std::string& flag, const std::string& text, Int min, Int max) {
  const auto value = ParseInteger<Int>(text);
  if (!value || *value < min || *value > max) {
    const std::string rule =
        max == std::numeric_limits<Int>::max()
            ? (min == std::numeric_limits<Int>::min() ? IntegerRangeText<Int>()
                                                      : fmt::format("an integer >= {}", min))
            : fmt::format("an integer in [{}, {}]", min, max);
    throw CLI::ValidationError(fmt::format("{} = \"{}\": must be {}", flag, text, rule));
  }
  return *value;
}

template <typename Int>
CLI::Option* AddIntegerFlag(CLI::App* command, const std::string& flag, std::optional<Int>& target,
                            const std::string& description, Int min,
                            Int max = std::numeric_limits<Int>::max()) {
  return command
      ->add_option_function<std::string>(
          flag,
          [&target, flag, min, max](const std::string& text) {
            target = ParseIntegerFlag<Int>(flag, text, min, max);
          },
          description)
      ->type_name("INT");
}

template <typename Int>
CLI::Option* AddIntegerFlag(CLI::App* command, const std::string& flag, Int& target,
                            const std::string& description, Int min,
                            Int max = std::numeric_limits<Int>::max()) {
  return command
      ->add_option_function<std::string>(
          flag,
          [&target, flag, min, max](const std::string& text) {
            target = ParseIntegerFlag<Int>(flag, text, min, max);
          },
          description)
      ->type_name("INT")
      ->default_str(std::to_string(target));
}

// A finite real in [min, max] (min excluded when `min_exclusive`).
inline CLI::Option* AddRealFlag(CLI::App* command, const std::string& flag, double& target,
                                const std::string& description, double min, bool min_exclusive,
                                double max = std::numeric_limits<double>::max()) {
  return command
      ->add_option_function<std::string>(
          flag,
          [&target, flag, min, min_exclusive, max](const std::string& text) {
            const auto value = ParseFiniteReal(text);
            const bool below = value && (min_exclusive ? *value <= min : *value < min);
            if (!value || below || *value > max) {
              const std::string rule =
                  max == std::numeric_limits<double>::max()
                      ? fmt::format("a finite number {} {}", min_exclusive ? ">" : ">=", min)
                      : fmt::format("a number in {}{}, {}]", min_exclusive ? "(" : "[", min, max);
              throw CLI::ValidationError(fmt::format("{} = \"{}\": must be {}", flag, text, rule));
            }
            target = *value;
          },
          description)
      ->type_name("FLOAT")
      ->default_str(fmt::format("{}", target));
}

// For options CLI11 converts itself (the positional reals of `robot`): refuses what
// ParseFiniteReal refuses, before the conversion.
inline const CLI::Validator kFiniteReal(
    [](std::string& text) {
      return ParseFiniteReal(text) ? std::string()
                                   : fmt::format("\"{}\": must be a finite number", text);
    },
    "FINITE");

}  // namespace trajbench::cli
