#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "trajbench/core/algorithm.h"
#include "trajbench/core/planning_view.h"

namespace trajbench {

// The version of the result-folder format (manifest.json, trials.jsonl; see results/FORMAT.md).
inline constexpr int kResultSchemaVersion = 1;

// One finished trial: one line of trials.jsonl.
struct TrialRecord {
  std::string problem;                                // the problem's label in the experiment
  std::string problem_name;                           // its registry name
  std::string algorithm;                              // the algorithm's label
  std::string algorithm_name;                         // its registry name
  nlohmann::json options = nlohmann::json::object();  // the algorithm's resolved options
  int trial = 0;
  std::uint64_t seed = 0;
  bool feasible = true;  // the best point meets the problem's constraints
  RunResult result;
  // How many times a restart wrapper (trajbench/algorithms/restart.h) started the algorithm
  // again within the trial; none when it ran unwrapped.
  std::optional<int> restarts;
  // A sampling-based planner's path as found (the best point is its reduction to n free
  // vertices); none for every other algorithm.
  std::optional<PlannedPath> path;
};

nlohmann::json ToJson(const TrialRecord& record);
// Throws InputError naming the missing or malformed field.
TrialRecord TrialRecordFromJson(const nlohmann::json& json);

// The records of a trials.jsonl file. A run killed while writing can leave a last line without
// its newline: it is not a finished trial, so it is skipped, and `valid_bytes` says where the
// complete lines end (a resumed run truncates the file there before appending).
struct TrialFile {
  std::filesystem::path source;  // the file read: trials.jsonl, or trials.jsonl.gz beside it
  std::vector<TrialRecord> records;
  std::vector<int> lines;  // each record's 1-based line number in the file
  std::uintmax_t valid_bytes = 0;
  bool had_partial_line = false;
};
// A missing file reads as empty; one that exists but cannot be read is an IoError. A malformed
// complete line is an InputError naming the file and the line number ("F line N: ...").
TrialFile ReadTrialFile(const std::filesystem::path& path);

}  // namespace trajbench

// The result folder (ResultFolder, LoadResultFolder, Manifest, ResultWriter) lives in
// result_folder.h; included here for the files that know it from this header.
#include "trajbench/results/result_folder.h"
