#pragma once

// The result folder's one owner (results/FORMAT.md): the typed manifest, the validating reader
// and the locked writer. Nothing else reads manifest keys or appends to trials.jsonl.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "trajbench/results/trial_record.h"

namespace trajbench {

// A problem's value bracketed by reference solvers: problem_info[label].reference, optional.
struct ReferenceInfo {
  double lb = 0;  // a lower bound on the optimum
  double ub = 0;  // the best value a reference solver found (an upper bound)
  double gap = 0;
  bool certified = false;  // lb is proven, not estimated
  std::string upper_method, lower_method, source;
};

// The bracket as the manifest, report.json and compare --json write it: lb, ub, gap,
// certified, upper_method, lower_method, source.
nlohmann::json ToJson(const ReferenceInfo& reference);

// manifest.json's problem_info[label].
struct ProblemInfo {
  std::string name;  // registry name
  int dimension = 0;
  std::vector<double> lower, upper;
  std::optional<double> best_known_value;
  nlohmann::json parameters = nlohmann::json::array();  // [{name, value, unit, description}]
  std::optional<ReferenceInfo> reference;
};

// Shard `index` of `count` (0 <= index < count) of a spec's trials: `run --shard K/N` runs only
// those and records it in the manifest (harness/shard.h has the assignment).
struct Shard {
  int index = 0;
  int count = 1;
  bool operator==(const Shard&) const = default;
};

// manifest.json, typed. `spec` keeps the resolved spec as written (the harness turns it back
// into an ExperimentSpec); the fields below are what readers need from it.
struct Manifest {
  int schema_version = kResultSchemaVersion;
  std::string trajbench_version, git_commit, compiler, nlopt_version, host, started_at;
  std::string spec_hash;
  std::string spec_name;
  std::uint64_t seed = 0;
  int trials = 0;                                   // per problem and algorithm
  std::vector<std::string> problems;                // labels, in the spec's order
  std::vector<std::string> problem_names;           // registry names, same order
  std::vector<std::int64_t> budgets;                // evaluations per trial, same order
  std::vector<std::string> algorithms;              // labels, in the spec's order
  std::vector<std::string> algorithm_names;         // registry names, same order
  std::map<std::string, ProblemInfo> problem_info;  // by problem label
  std::optional<Shard> shard;                       // a shard's folder (run --shard); else none
  nlohmann::json spec;
};

// Throws InputError naming `where` and the missing or malformed field.
Manifest ManifestFromJson(const nlohmann::json& json, const std::string& where);

// The most trials per (problem, algorithm) and in a whole spec that a folder may hold: far
// beyond any study, and small enough that the task list fits in memory. Specs beyond either
// are refused before any work.
inline constexpr int kMaxTrialsPerCell = 100000;
inline constexpr std::int64_t kMaxTrialsPerSpec = 10000000;

// (problem label, algorithm label, trial index).
using TrialKey = std::tuple<std::string, std::string, int>;

// A result folder as every reader sees it: every record checked against the manifest by the
// rules of results/FORMAT.md, "What a reader checks" (labels and names, trial index, seed,
// evaluations, times, the best point's length, finiteness and box, a failure's message, the
// trace), no (problem, algorithm, trial) twice.
struct ResultFolder {
  std::filesystem::path path;
  nlohmann::json manifest;  // manifest.json as written; prefer `info`
  Manifest info;
  std::vector<TrialRecord> trials;
  std::vector<std::string> problems;         // labels, in the spec's order
  std::vector<std::string> algorithms;       // labels, in the spec's order
  std::map<std::string, double> best_known;  // per problem label, where the problem has one
  std::vector<TrialKey> missing;   // the spec's trials not in trials.jsonl, in the spec's order
  std::uintmax_t valid_bytes = 0;  // where trials.jsonl's complete lines end
  bool had_partial_line = false;   // its last line was cut short (a killed run)

  bool complete() const { return missing.empty(); }
  int expected_trials() const { return static_cast<int>(trials.size() + missing.size()); }
  // The trials of one (problem, algorithm) cell, by trial index.
  std::vector<const TrialRecord*> TrialsOf(const std::string& problem,
                                           const std::string& algorithm) const;
};

// The trials of every (problem, algorithm) cell of a folder at once, each cell as TrialsOf gives
// it: one pass over the folder, for readers that visit every cell (TrialsOf scans the whole
// folder for each). Holds pointers into `folder`, which must outlive it and stay unchanged.
class TrialsByCell {
 public:
  explicit TrialsByCell(const ResultFolder& folder);
  // Empty when the cell has no trial.
  const std::vector<const TrialRecord*>& Of(const std::string& problem,
                                            const std::string& algorithm) const;

 private:
  std::map<std::pair<std::string, std::string>, std::vector<const TrialRecord*>> cells_;
  std::vector<const TrialRecord*> none_;
};

// The one validation of a folder: report, compare, merge, export-ioh, reproduce, run --resume
// and Python's load all read through it. Throws InputError for a path that is not UTF-8, no
// manifest.json, a malformed one, or a malformed or invalid record, as "DIR/trials.jsonl line N
// (trial T of P / A): field F: what is wrong". Missing trials are not an error: see `missing`.
ResultFolder LoadResultFolder(const std::filesystem::path& dir);

// Throws InputError naming `what` ("the result folder") and the path when the path is not valid
// UTF-8: the result files are JSON, and a path they hold must be UTF-8 text.
void RefuseNonUtf8Path(const std::filesystem::path& path, std::string_view what);

// The manifest's "started_at" and "host": UTC now as ISO 8601, and this machine's name.
std::string UtcTimestamp();
std::string HostName();

// "N of M trials; missing: P / A trials 3-9, ..." for a partial folder, "" for a complete one.
std::string DescribeMissing(const ResultFolder& folder, std::size_t max_cells = 8);

// Throws the IoError that ResultWriter throws when another process holds DIR's lock; takes no
// lock and creates nothing. A run looks first, so that a folder in use is reported as in use
// (naming the holder) before anything is said about its contents.
void RefuseIfLocked(const std::filesystem::path& dir);

// The one writer of a result folder. Creating it creates the folder if needed and takes an
// exclusive lock (flock on DIR/trajbench.lock, which records the holder's pid, host and start
// time) held until it is destroyed; a folder locked by another process is an IoError naming
// that process. Every write goes through it.
class ResultWriter {
 public:
  explicit ResultWriter(const std::filesystem::path& dir);
  ~ResultWriter();
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  bool has_manifest() const;
  bool has_trials() const;  // trials.jsonl exists and is not empty

  // Writes manifest.json through a temporary file and a rename.
  void WriteManifest(const nlohmann::json& manifest);
  // Cuts trials.jsonl to its complete lines (after a killed run), then opens it for appends.
  void OpenTrials(std::uintmax_t valid_bytes);
  // One line, one write(); throws IoError when it cannot be written.
  void Append(const TrialRecord& record);

  static constexpr const char* kLockFile = "trajbench.lock";

 private:
  std::filesystem::path dir_;
  int lock_fd_ = -1;
  int trials_fd_ = -1;
};

}  // namespace trajbench
