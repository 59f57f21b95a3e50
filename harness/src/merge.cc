#include "trajbench/harness/merge.h"

#include <fmt/format.h>

#include <map>

#include "trajbench/core/error.h"

namespace trajbench {
namespace {

// A record as merge compares it: everything but the wall time, which differs between two runs
// of the same trial.
std::string Comparable(const TrialRecord& record) {
  nlohmann::json json = ToJson(record);
  json.erase("wall_seconds");
  return json.dump();
}

bool SameFolder(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  return std::filesystem::exists(a, error) && std::filesystem::exists(b, error) &&
         std::filesystem::equivalent(a, b, error);
}

}  // namespace

MergeOutcome MergeResultFolders(const std::filesystem::path& out,
                                const std::vector<std::filesystem::path>& inputs,
                                bool allow_incomplete) {
  if (inputs.empty()) throw InputError("merge: give at least one folder to merge");
  RefuseNonUtf8Path(out, "merge: the output folder");
  for (const auto& input : inputs) RefuseNonUtf8Path(input, "the result folder");
  for (const auto& input : inputs) {
    if (SameFolder(out, input)) {
      throw InputError(
          fmt::format("merge: the output {} is also an input; write the merge into a new folder",
                      out.string()));
    }
  }
  std::error_code ignored;
  if (std::filesystem::exists(out / "manifest.json", ignored) ||
      (std::filesystem::exists(out / "trials.jsonl", ignored) &&
       std::filesystem::file_size(out / "trials.jsonl", ignored) > 0)) {
    throw InputError(
        fmt::format("merge: {} already holds results; choose a new folder (nothing was changed)",
                    out.string()));
  }
  // Anything else in OUT would end up beside the merged results as if it belonged to them.
  if (std::filesystem::exists(out, ignored) &&
      (!std::filesystem::is_directory(out, ignored) ||
       std::filesystem::directory_iterator(out, ignored) != std::filesystem::directory_iterator())) {
    throw InputError(fmt::format(
        "merge: {} exists and is not an empty folder; write the merge into a new or empty "
        "folder (nothing was changed)",
        out.string()));
  }

  MergeOutcome outcome;
  std::vector<ResultFolder> folders;
  for (const auto& input : inputs) {
    folders.push_back(LoadResultFolder(input));
    const ResultFolder& folder = folders.back();
    if (folder.info.spec_hash != folders.front().info.spec_hash) {
      throw InputError(fmt::format(
          "merge: {} was written by another spec (spec hash {}, while {} has {}); only folders "
          "of one spec merge (nothing was written)",
          input.string(), folder.info.spec_hash, inputs.front().string(),
          folders.front().info.spec_hash));
    }
    if (folder.had_partial_line) outcome.partial_lines.push_back(input);
  }

  // Every trial once, from the first input that has it.
  std::map<TrialKey, std::pair<const TrialRecord*, std::size_t>> trials;
  for (std::size_t i = 0; i < folders.size(); ++i) {
    for (const TrialRecord& record : folders[i].trials) {
      const TrialKey key{record.problem, record.algorithm, record.trial};
      const auto [it, inserted] = trials.emplace(key, std::make_pair(&record, i));
      if (inserted) continue;
      if (Comparable(*it->second.first) != Comparable(record)) {
        throw InputError(fmt::format(
            "merge: trial {} of {} / {} is in {} and in {} with different results; the shards "
            "overlap and disagree (nothing was written)",
            record.trial, record.problem, record.algorithm, inputs[it->second.second].string(),
            inputs[i].string()));
      }
      ++outcome.duplicates;
    }
  }
  outcome.trials = static_cast<int>(trials.size());

  const Manifest& m = folders.front().info;
  ResultFolder merged;  // for the missing list and its summary
  merged.path = out;
  merged.info = m;
  std::vector<const TrialRecord*> ordered;
  for (const auto& problem : m.problems) {
    for (const auto& algorithm : m.algorithms) {
      for (int t = 0; t < m.trials; ++t) {
        const auto it = trials.find({problem, algorithm, t});
        if (it == trials.end()) {
          merged.missing.push_back({problem, algorithm, t});
        } else {
          ordered.push_back(it->second.first);
        }
      }
    }
  }
  merged.trials.resize(ordered.size());  // DescribeMissing counts them
  outcome.missing = merged.missing;
  outcome.missing_text = DescribeMissing(merged);
  if (!outcome.missing.empty() && !allow_incomplete) return outcome;

  nlohmann::json manifest = folders.front().manifest;
  manifest.erase("shard");
  nlohmann::json sources = nlohmann::json::array();
  for (std::size_t i = 0; i < folders.size(); ++i) {
    const Manifest& info = folders[i].info;
    sources.push_back({{"folder", inputs[i].string()},
                       {"shard", info.shard ? nlohmann::json{{"index", info.shard->index},
                                                             {"count", info.shard->count}}
                                            : nlohmann::json(nullptr)},
                       {"host", info.host},
                       {"started_at", info.started_at}});
  }
  manifest["merged_from"] = sources;
  ResultWriter writer(out);
  if (writer.has_manifest() || writer.has_trials()) {  // written since the first look
    throw InputError(
        fmt::format("merge: {} already holds results; choose a new folder (nothing was changed)",
                    out.string()));
  }
  writer.WriteManifest(manifest);
  writer.OpenTrials(0);
  for (const TrialRecord* record : ordered) writer.Append(*record);
  outcome.written = true;
  return outcome;
}

}  // namespace trajbench
