#pragma once

// Scale-out without MPI: one spec's trials split into N fixed shards, each run as its own
// process (a Slurm array task, a Kubernetes indexed job, a GNU parallel slot) into its own result
// folder, and the folders merged back into one (merge.h).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "trajbench/results/result_folder.h"  // Shard

namespace trajbench {

// The most shards a spec may be split into: far beyond any job array, small enough to print.
inline constexpr int kMaxShards = 1000000;

// "K/N" with 0 <= K < N <= kMaxShards; InputError naming the text and the broken rule.
Shard ParseShard(const std::string& text);

// The shard of a Slurm array task: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (0 when MIN is
// unset), N = SLURM_ARRAY_TASK_COUNT. `env` looks a variable up (std::getenv in the CLI, a map in
// tests). InputError naming the variable when one is missing or not a number, or K is outside
// [0, N) (an array with a step, --array=0-9:2, has ids that are not 0..N-1).
Shard ShardFromSlurm(const std::function<std::optional<std::string>(const char*)>& env);

// The fixed assignment of tasks to shards (docs/scale-out.md): tasks sorted by expected cost,
// longest first (ties keep the given order), each given to the shard with the least expected
// cost so far (ties: the lowest index). The greedy longest-processing-time rule, so every shard
// is within one task's cost of the mean. Returns each task's shard, in the given order.
std::vector<int> AssignShards(const std::vector<double>& expected_costs, int count);

}  // namespace trajbench
