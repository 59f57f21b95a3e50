#include "trajbench/core/parse.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

namespace trajbench {
namespace {

// Decimal digits with an optional leading '-', nothing else: from_chars never takes "0x" or
// '+', and a stop before the end (a fraction, a letter) is a refusal, as is out of range.
template <typename Int>
std::optional<Int> Digits(const std::string& text) {
  Int value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || stop != end) return {};
  return value;
}

// An integral real within +-2^53 ("1e3", "1000.0"), as a double.
std::optional<double> IntegralReal(std::string_view text) {
  const auto real = ParseFiniteReal(text);
  if (!real || std::floor(*real) != *real || std::fabs(*real) > kMaxExactInteger) return {};
  return real;
}

bool LooksLikeDecimalInteger(const std::string& text) {
  const std::size_t first = !text.empty() && text[0] == '-' ? 1 : 0;
  return text.size() > first && text.find_first_not_of("0123456789", first) == std::string::npos;
}

}  // namespace

std::string TrimSpaces(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

std::optional<double> ParseFiniteReal(std::string_view text) {
  // No spaces either side: a number means exactly what it says (" 5" is not 5, as "+5" is not).
  const std::string token(text);
  // from_chars takes "nan", "inf" and "infinity"; a finite number starts with a digit, a sign or
  // a point, and then never needs a letter other than the exponent's 'e'.
  if (token.find_first_not_of("0123456789+-.eE") != std::string::npos) return {};
  double value = 0;
  const char* end = token.data() + token.size();
  const auto [stop, ec] = std::from_chars(token.data(), end, value);
  if (token.empty() || ec != std::errc() || stop != end || !std::isfinite(value)) return {};
  return value;
}

namespace detail {

std::optional<std::int64_t> ParseSigned(std::string_view text) {
  const std::string token(text);
  if (LooksLikeDecimalInteger(token)) return Digits<std::int64_t>(token);
  if (const auto real = IntegralReal(token)) return static_cast<std::int64_t>(*real);
  return {};
}

std::optional<std::uint64_t> ParseUnsigned(std::string_view text) {
  const std::string token(text);
  if (LooksLikeDecimalInteger(token)) {
    if (token[0] == '-') {  // "-0" is zero; any other negative is out of range
      const auto value = Digits<std::int64_t>(token);
      if (value && *value == 0) return 0;
      return {};
    }
    return Digits<std::uint64_t>(token);
  }
  if (const auto real = IntegralReal(token); real && *real >= 0)
    return static_cast<std::uint64_t>(*real);
  return {};
}

std::optional<std::int64_t> JsonSigned(const nlohmann::json& value) {
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return {};
    return static_cast<std::int64_t>(v);
  }
  if (value.is_number_integer()) return value.get<std::int64_t>();
  if (value.is_number_float()) {
    const double v = value.get<double>();
    if (!std::isfinite(v) || std::floor(v) != v || std::fabs(v) > kMaxExactInteger) return {};
    return static_cast<std::int64_t>(v);
  }
  return {};
}

std::optional<std::uint64_t> JsonUnsigned(const nlohmann::json& value) {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer()) {
    const auto v = value.get<std::int64_t>();
    if (v < 0) return {};
    return static_cast<std::uint64_t>(v);
  }
  const auto v = JsonSigned(value);
  if (!v || *v < 0) return {};
  return static_cast<std::uint64_t>(*v);
}

}  // namespace detail

std::optional<double> JsonFiniteReal(const nlohmann::json& value) {
  if (!value.is_number()) return {};
  const double v = value.get<double>();
  if (!std::isfinite(v)) return {};
  return v;
}

double ParseFiniteRealOrThrow(std::string_view text, std::string_view what) {
  if (const auto value = ParseFiniteReal(text)) return *value;
  throw InputError(fmt::format("{} = \"{}\": must be a finite number", what, text));
}

std::vector<std::string> SplitListText(std::string_view text) {
  std::string body = TrimSpaces(text);
  if (body.size() >= 2 && body.front() == '[' && body.back() == ']') {
    body = TrimSpaces(std::string_view(body).substr(1, body.size() - 2));
  }
  std::vector<std::string> items;
  if (body.empty()) return items;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = body.find_first_of(",;", start);
    items.push_back(TrimSpaces(std::string_view(body).substr(
        start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos) return items;
    start = end + 1;
  }
}

}  // namespace trajbench
