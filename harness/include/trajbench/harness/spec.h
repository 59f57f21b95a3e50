#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "trajbench/core/json.h"  // IsValidUtf8
#include "trajbench/harness/registries.h"

namespace trajbench {

struct ProblemSpec {
  std::string name;   // registry name
  std::string label;  // unique within the experiment; the name when not given
  nlohmann::json options = nlohmann::json::object();
  std::int64_t budget = 0;  // evaluations per trial on this problem; 0: the experiment's
  // The options are k=v text (ParseProblemArgument: strings read by each option's type), not
  // a JSON object, where "50" for an integer option is refused.
  bool options_as_text = false;
};

// What an algorithm entry changes on one problem (the paper tunes H, W, S and the number of
// stages per experiment).
struct AlgorithmOverride {
  nlohmann::json options = nlohmann::json::object();  // merged over the entry's options
  nlohmann::json staged;                              // replaces the entry's staging when not null
};

struct AlgorithmSpec {
  std::string name;
  std::string label;
  nlohmann::json options = nlohmann::json::object();
  // Staged refinement's options (trajbench/algorithms/staged.h: {"stages": K, "shrink": r},
  // every one given once resolved), or null: not staged.
  nlohmann::json staged;
  // Restarts until the budget is spent (trajbench/algorithms/restart.h:
  // {"population_factor": f}, every option given once resolved), or null: no restarts.
  nlohmann::json restart;
  std::map<std::string, AlgorithmOverride> per_problem;  // by problem label
  bool options_as_text = false;  // as ProblemSpec's: from `-a name:k=v`, not from JSON

  // The options and staging (null: none) that apply on the problem labelled `problem`.
  nlohmann::json OptionsFor(const std::string& problem) const;
  nlohmann::json StagedFor(const std::string& problem) const;
};

// The most threads a run may ask for: beyond that thread creation fails (libgomp gives up near
// 20,000) long before a machine has the cores to use them.
inline constexpr int kMaxThreads = 1024;

// Problems x algorithms x trials. Trial t of (problem P, algorithm A) is seeded with
// DeriveSeed(seed, P's label, A's label, t), so it does not depend on the other entries, the
// thread count or the order in which trials finish.
struct ExperimentSpec {
  std::string name = "experiment";
  std::uint64_t seed = 1;
  int trials = 1;
  std::int64_t budget = 10000;  // evaluations per trial, unless a problem sets its own
  // When set, the label of an algorithm whose own evaluation count on each problem (one run
  // of it, e.g. H + 2 S W for the GA, times its stages) becomes that problem's budget for
  // every algorithm: the paper's equal-budget comparison. The runner fills ProblemSpec::budget
  // with it once the problems are built.
  std::string budget_from;
  int threads = 1;  // at most this many cores busy, 1 to kMaxThreads
  std::vector<ProblemSpec> problems;
  std::vector<AlgorithmSpec> algorithms;
  // How trials are contained (docs/contained-trials.md): "auto", "always", "never", or empty
  // (not given: the command line decides, auto by default); and the wall-clock limit of one
  // isolated trial in seconds, 0 for none. Neither changes a result, so neither is hashed.
  std::string isolate;
  double trial_timeout = 0.0;
  // The file LoadSpec read it from, or empty; the runner names it in Resolve's errors
  // ("spec.json: algorithms[0] (es11): ..."). Not part of the spec's hash or its JSON.
  std::string source;

  // Fills empty labels, resolves every option to its final value (defaults included) and
  // checks everything against `registries`, so a bad spec fails before any trial runs.
  // Throws InputError naming the field.
  void Resolve(const Registries& registries);

  std::int64_t BudgetFor(const ProblemSpec& problem) const {
    return problem.budget > 0 ? problem.budget : budget;
  }
};

// The longest label of a problem or algorithm, in bytes.
inline constexpr std::size_t kMaxLabelBytes = 100;

// Reads a spec from JSON; `source` (a file name) prefixes every error, with the field:
// "paper.json: problems[1].budget: must be an integer >= 1".
ExperimentSpec SpecFromJson(const nlohmann::json& json, const std::string& source);
ExperimentSpec LoadSpec(const std::filesystem::path& path);

// The most a spec or suite file may hold: the largest real one is a few kB, so anything near
// this is not a spec (a device such as /dev/zero, a data file given by mistake).
inline constexpr std::size_t kMaxSpecFileBytes = std::size_t{16} << 20;
// The text of a spec or suite file; InputError naming `path` when it cannot be read or holds
// more than kMaxSpecFileBytes (read no further than that).
std::string ReadSpecFile(const std::filesystem::path& path);
nlohmann::json ToJson(const ExperimentSpec& spec);

// The hash of what decides a resolved spec's results (everything but `threads` and `name`),
// as 16 hex digits. A resumed run must match it.
std::string SpecHash(const ExperimentSpec& spec);

// One field of a JSON object in a spec file. SpecFromJson accepts exactly the fields listed
// here for each object (any other is refused with the list), and `trajbench list spec-fields`
// prints this table for the reference, so the parser and the documentation have one owner.
struct SpecField {
  std::string name;
  std::string type;  // as written in JSON: "integer", "string", "object", "list"
  std::string rule;  // the constraint the parser checks ("must be >= 1"), or empty
  // The value when the field is absent: JSON ("\"experiment\"", "1", "{}"), or words when it is
  // no fixed value ("the name"), or "required".
  std::string fallback;
  std::string meaning;  // one line
};
struct SpecObject {
  std::string path;     // where the object stands in the file: "(top level)", "problems[i]", ...
  std::string meaning;  // one line
  std::vector<SpecField> fields;
};
// The spec file's objects, the top level first; the defaults are ExperimentSpec's own.
const std::vector<SpecObject>& SpecObjects();
// The names of the fields of the object at `path` of SpecObjects (logic_error when none is).
std::vector<std::string> SpecFieldNames(std::string_view path);

// "name" or "name:key=value,key=value" as given on the command line.
ProblemSpec ParseProblemArgument(const std::string& text);
// The same, optionally labelled: "label=name" or "label=name:key=value,...". The label is what
// comes before a '=' that precedes every ':' (an option's '=' always follows the name's ':'),
// so `mine=external:command=./client` is the external client labelled "mine".
AlgorithmSpec ParseAlgorithmArgument(const std::string& text);

}  // namespace trajbench
