// libFuzzer target: one trials.jsonl line through ParseJson and TrialRecordFromJson; a record
// that reads must write back and read again to the same record.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/results/trial_record.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  trajbench::TrialRecord record;
  try {
    record = trajbench::TrialRecordFromJson(trajbench::ParseJson(text, "trials.jsonl:1"));
  } catch (const trajbench::InputError&) {
    return 0;
  }
  const trajbench::TrialRecord again = trajbench::TrialRecordFromJson(
      trajbench::ParseJson(trajbench::ToJson(record).dump(), "written record"));
  if (again.trial != record.trial || again.seed != record.seed ||
      again.result.evaluations != record.result.evaluations || again.problem != record.problem)
    std::abort();
  return 0;
}
