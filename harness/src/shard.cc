#include "trajbench/harness/shard.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <numeric>
#include <queue>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

// A whole decimal number, nothing before or after it.
std::optional<std::int64_t> ParseWhole(const std::string& text) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || ptr != end) return std::nullopt;
  return value;
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto index = slash == std::string::npos ? std::nullopt : ParseWhole(text.substr(0, slash));
  const auto count = slash == std::string::npos ? std::nullopt : ParseWhole(text.substr(slash + 1));
  if (!index || !count) {
    throw InputError(fmt::format(
        "--shard '{}': must be K/N (shard K of N, 0 <= K < N), e.g. 0/4, or 'auto'", text));
  }
  if (*count < 1 || *count > kMaxShards) {
    throw InputError(
        fmt::format("--shard '{}': N = {} must be in [1, {}]", text, *count, kMaxShards));
  }
  if (*index < 0 || *index >= *count) {
    throw InputError(
        fmt::format("--shard '{}': K = {} must be in [0, {}] (shards are numbered from 0)", text,
                    *index, *count - 1));
  }
  return {static_cast<int>(*index), static_cast<int>(*count)};
}

Shard ShardFromSlurm(const std::function<std::optional<std::string>(const char*)>& env) {
  const auto number = [&](const char* name, bool required) -> std::optional<std::int64_t> {
    const auto text = env(name);
    if (!text) {
      if (!required) return std::nullopt;
      throw InputError(fmt::format(
          "--shard auto: {} is not set; it is for Slurm array jobs (sbatch --array=0-N), give "
          "--shard K/N elsewhere",
          name));
    }
    const auto value = ParseWhole(*text);
    if (!value)
      throw InputError(fmt::format("--shard auto: {} = '{}' is not a number", name, *text));
    return value;
  };
  const std::int64_t id = *number("SLURM_ARRAY_TASK_ID", true);
  const std::int64_t count = *number("SLURM_ARRAY_TASK_COUNT", true);
  const std::int64_t min = number("SLURM_ARRAY_TASK_MIN", false).value_or(0);
  // Both are any int64 a user sets, so ID - MIN may not fit (fuzz/regressions/shard/).
  std::int64_t index = 0;
  const bool overflow = __builtin_sub_overflow(id, min, &index);
  if (overflow || count < 1 || count > kMaxShards || index < 0 || index >= count) {
    throw InputError(fmt::format(
        "--shard auto: SLURM_ARRAY_TASK_ID {} - SLURM_ARRAY_TASK_MIN {}{} is not a shard of "
        "SLURM_ARRAY_TASK_COUNT {} (0 .. {}): give the array as --array=0-{} without a step",
        id, min, overflow ? "" : fmt::format(" = {}", index), count, count - 1, count - 1));
  }
  return {static_cast<int>(index), static_cast<int>(count)};
}

std::vector<int> AssignShards(const std::vector<double>& expected_costs, int count) {
  std::vector<std::size_t> order(expected_costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return expected_costs[x] > expected_costs[y];
  });
  // (load, shard): the least loaded first, then the lowest index.
  using Load = std::pair<double, int>;
  std::priority_queue<Load, std::vector<Load>, std::greater<Load>> loads;
  for (int k = 0; k < count; ++k) loads.push({0.0, k});
  std::vector<int> shard(expected_costs.size(), 0);
  for (const std::size_t task : order) {
    auto [load, k] = loads.top();
    loads.pop();
    shard[task] = k;
    loads.push({load + expected_costs[task], k});
  }
  return shard;
}

}  // namespace trajbench
