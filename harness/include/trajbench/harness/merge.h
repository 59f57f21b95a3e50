#pragma once

// `trajbench merge OUT DIR...`: shard folders of one spec (run --shard K/N, or any folders of
// the same spec) joined into one result folder that report, compare and export-ioh read like
// a single run's.

#include <filesystem>
#include <string>
#include <vector>

#include "trajbench/results/result_folder.h"

namespace trajbench {

struct MergeOutcome {
  int trials = 0;      // distinct trials found in the inputs (written when `written`)
  int duplicates = 0;  // trials found identical in more than one input, written once
  std::vector<std::filesystem::path> partial_lines;  // inputs whose cut-short last line was skipped
  std::vector<TrialKey> missing;                     // the spec's trials in no input
  std::string missing_text;                          // DescribeMissing's summary, "" if none
  bool written = false;
};

// Reads and checks every input before anything is written: each must load (LoadResultFolder's
// rules; a cut-short last line is skipped, as readers do) and carry the first input's spec
// hash, else InputError naming the folder. A trial in two inputs must have the same record
// apart from `wall_seconds`, else InputError naming both folders and the trial. `out` must not
// be an input nor hold results already. When trials are missing and `allow_incomplete` is
// false, nothing is written (the caller lists `missing` and exits 1). Otherwise `out` gets the
// first input's manifest without its `shard`, with `merged_from` (each input's folder, shard,
// host, started_at), and every trial in the spec's order, through a ResultWriter.
MergeOutcome MergeResultFolders(const std::filesystem::path& out,
                                const std::vector<std::filesystem::path>& inputs,
                                bool allow_incomplete);

}  // namespace trajbench
