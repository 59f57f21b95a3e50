#include "format.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace trajbench::detail {

std::string Number(double value) {
  if (std::isnan(value)) return "-";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{:.7g}", value);
}

std::string ShortNumber(double value) {
  return std::isfinite(value) ? fmt::format("{:.4g}", value) : Number(value);
}

std::string CsvNumber(double value) {
  if (std::isnan(value)) return "nan";
  return std::isfinite(value) ? fmt::format("{}", value) : Number(value);
}

std::string Probability(double p) {
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p);
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

nlohmann::json JsonNumber(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json ToJson(const Descriptive& d) {
  nlohmann::json json = {{"n", d.n}};
  for (const auto& [name, field] : kDescriptiveFields) json[name] = JsonNumber(d.*field);
  return json;
}

double NumberFromJson(const nlohmann::json& json) {
  return json.is_null() ? std::numeric_limits<double>::infinity() : json.get<double>();
}

}  // namespace trajbench::detail
