// The smallest useful client of the ask/tell protocol (algorithms/EXTERNAL.md), in C-style C++
// with stdio only: random search in batches of argv[1] (default 100). bench/python_overhead.py runs
// it to measure the protocol's own cost per evaluation, which a client that does little else
// leaves visible.
#include <algorithm>
#include <cerrno>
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
  if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf(
        "usage: trajbench_external_client [BATCH]\n"
        "  random search over the ask/tell protocol on stdin/stdout (algorithms/EXTERNAL.md), in\n"
        "  batches of BATCH points (1 to 1000000, default 100); run by the external algorithm\n");
    return 0;
  }
  long long batch = 100;
  if (argc > 2) {
    std::fprintf(stderr, "error: one argument at most, BATCH; see --help\n");
    return 2;
  }
  if (argc == 2) {
    char* end = nullptr;
    errno = 0;
    batch = std::strtoll(argv[1], &end, 10);
    if (end == argv[1] || *end != '\0' || errno != 0 || batch < 1 || batch > 1000000) {
      std::fprintf(stderr, "error: BATCH = \"%s\": must be an integer in [1, 1000000]\n", argv[1]);
      return 2;
    }
  }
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
