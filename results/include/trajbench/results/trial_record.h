#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trajbench/core/algorithm.h"

namespace trajbench {

// The version of the result-folder format (manifest.json, trials.jsonl; see results/FORMAT.md).
inline constexpr int kResultSchemaVersion = 1;

// One finished trial: one line of trials.jsonl.
struct TrialRecord {
  std::string problem;         // the problem's label in the experiment
  std::string problem_name;    // its registry name
  std::string algorithm;       // the algorithm's label
  std::string algorithm_name;  // its registry name
  nlohmann::json options = nlohmann::json::object();  // the algorithm's resolved options
  int trial = 0;
  std::uint64_t seed = 0;
  bool feasible = true;  // the best point meets the problem's constraints
  RunResult result;
};

nlohmann::json ToJson(const TrialRecord& record);
// Throws InputError naming the missing or malformed field.
TrialRecord TrialRecordFromJson(const nlohmann::json& json);

// The records of a trials.jsonl file. A run killed while writing can leave a last line without
// its newline: it is not a finished trial, so it is skipped, and `valid_bytes` says where the
// complete lines end (a resumed run truncates the file there before appending).
struct TrialFile {
  std::vector<TrialRecord> records;
  std::uintmax_t valid_bytes = 0;
  bool had_partial_line = false;
};
// A missing file reads as empty. A malformed complete line is an InputError naming the file
// and the line number.
TrialFile ReadTrialFile(const std::filesystem::path& path);

// A result folder as the report and the comparison read it.
struct ResultFolder {
  std::filesystem::path path;
  nlohmann::json manifest;
  std::vector<TrialRecord> trials;
  std::vector<std::string> problems;    // labels, in the spec's order
  std::vector<std::string> algorithms;  // labels, in the spec's order
  std::map<std::string, double> best_known;  // per problem label, where the problem has one
};
// Throws InputError naming the folder and the missing or broken file.
ResultFolder LoadResultFolder(const std::filesystem::path& dir);

}  // namespace trajbench
