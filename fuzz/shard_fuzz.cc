// libFuzzer target: the shard a run is given, `--shard K/N` (ParseShard) and `--shard auto`
// (ShardFromSlurm). The whole input is the K/N text; split at newlines, its first three lines are
// SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT (a missing line is an
// unset variable). A shard taken must satisfy 0 <= index < count; bad input must end in
// InputError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trajbench/core/error.h"
#include "trajbench/harness/shard.h"

namespace {

void Check(const trajbench::Shard& shard) {
  if (shard.index < 0 || shard.index >= shard.count || shard.count > trajbench::kMaxShards) {
    std::abort();  // a shard outside its own rules was accepted
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Check(trajbench::ParseShard(text));
  } catch (const trajbench::InputError&) {
  }
  std::vector<std::string> lines;
  std::string_view rest = text;
  while (lines.size() < 3 && !rest.empty()) {
    const auto end = rest.find('\n');
    lines.emplace_back(rest.substr(0, end));
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
  }
  const auto env = [&](const char* name) -> std::optional<std::string> {
    const std::string_view key = name;
    const std::size_t i = key == "SLURM_ARRAY_TASK_ID"      ? 0
                          : key == "SLURM_ARRAY_TASK_MIN"   ? 1
                          : key == "SLURM_ARRAY_TASK_COUNT" ? 2
                                                            : 3;
    if (i >= lines.size()) return std::nullopt;
    return lines[i];
  };
  try {
    Check(trajbench::ShardFromSlurm(env));
  } catch (const trajbench::InputError&) {
  }
  return 0;
}
