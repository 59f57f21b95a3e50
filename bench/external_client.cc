// The smallest useful client of the ask/tell protocol (algorithms/EXTERNAL.md), in C-style C++
// with stdio only: random search in batches of argv[1] (default 100). bench/python_overhead.py runs
// it to measure the protocol's own cost per evaluation, which a client that does little else
// leaves visible.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

const char* After(const char* text, const char* key) {
  const char* at = std::strstr(text, key);
  return at ? at + std::strlen(key) : nullptr;
}

// The numbers of a JSON array of numbers that starts at `text` (just after its '[').
std::vector<double> Numbers(const char* text) {
  std::vector<double> values;
  while (text && *text && *text != ']') {
    char* end = nullptr;
    values.push_back(std::strtod(text, &end));
    text = end;
    while (*text == ',' || *text == ' ') ++text;
  }
  return values;
}

std::uint64_t SplitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

int main(int argc, char** argv) {
  const long long batch = argc > 1 ? std::atoll(argv[1]) : 100;
  char* line = nullptr;
  std::size_t capacity = 0;
  if (getline(&line, &capacity, stdin) < 0) return 1;
  const std::vector<double> lower = Numbers(After(line, "\"lower\":["));
  const std::vector<double> upper = Numbers(After(line, "\"upper\":["));
  const char* budget = After(line, "\"budget\":");
  const char* seed = After(line, "\"seed\":");
  if (lower.empty() || lower.size() != upper.size() || !budget || !seed) return 2;
  long long remaining = std::atoll(budget);
  std::uint64_t state = std::strtoull(seed, nullptr, 10);
  std::string message;
  char number[40];
  while (remaining > 0) {
    const long long count = std::min(batch, remaining);
    message = "{\"type\":\"ask\",\"points\":[";
    for (long long j = 0; j < count; ++j) {
      message += j ? ",[" : "[";
      for (std::size_t i = 0; i < lower.size(); ++i) {
        const double u = static_cast<double>(SplitMix64(state) >> 11) * 0x1.0p-53;
        const double x = std::min(upper[i], lower[i] + u * (upper[i] - lower[i]));
        std::snprintf(number, sizeof number, i ? ",%.17g" : "%.17g", x);
        message += number;
      }
      message += ']';
    }
    message += "]}\n";
    std::fwrite(message.data(), 1, message.size(), stdout);
    std::fflush(stdout);
    if (getline(&line, &capacity, stdin) < 0) return 1;
    const char* left = After(line, "\"remaining\":");
    if (!left) return 1;
    remaining = std::atoll(left);
  }
  std::free(line);
  return 0;
}
