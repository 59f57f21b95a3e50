#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "trajbench/harness/spec.h"

namespace trajbench {

// A benchmark suite is data, a spec file with a few more fields (format below),
// embedded in the library like the paper's specs (experiments/suites/*.json) so that an
// installed `trajbench run --suite trajbench-v1` needs no source tree.
//
//   {"suite": "trajbench-v1", "version": 1, "instances_hash": "16 hex digits",
//    "description": "...", "seed": S, "threads": T,
//    "problems": [{"label", "name", "options", "why": "one line", "awaiting_reference": bool}],
//    "algorithms": [... as in a spec ...],
//    "scales": {"quick": {JSON merge patch of the spec}, "full": {...}}}
//
// A scale's patch may also hold "restart": the restart policy of the algorithms a user adds to
// the scale's own with `-a` (so that every algorithm spends its budget, as the scale's own that
// can stop early do by their entry's "restart").
//
// Every other top-level field is the spec's own. A scale is an RFC 7386 merge patch over the
// spec's fields (trials, budget, algorithms, ...): the suite's instances never change with it.
// The instances are frozen by `instances_hash`: the hash of every problem's label, name and
// options (InstancesHash); a suite whose instances no longer match its hash is refused, so an
// instance changes only together with its hash, and a test pins each version's hash, so the
// hash changes only with a new version.
struct SuiteInstance {
  std::string label;
  std::string name;  // the registry name: the instance's family
  nlohmann::json options = nlohmann::json::object();
  std::string why;                  // why it is in the suite, one line
  bool awaiting_reference = false;  // no certified reference yet (the 3D instances)
};

struct Suite {
  std::string name;
  int version = 0;
  std::string description;
  std::string instances_hash;
  std::vector<SuiteInstance> instances;
  nlohmann::json spec;                           // the spec's fields, the scales' base
  std::map<std::string, nlohmann::json> scales;  // by name: a merge patch of `spec`
  // By scale: the restart policy (trajbench/algorithms/restart.h) of an algorithm that `-a`
  // adds to the scale's own, its field "restart" (null: none). Not part of the scale's spec.
  std::map<std::string, nlohmann::json> added_restart;
  std::string source;  // the file, for messages

  // The spec of one scale, named "<suite>@<scale>"; InputError for an unknown scale.
  ExperimentSpec Spec(const std::string& scale) const;
};

// The fields a suite file has beyond a spec's (SpecObjects): its top level's own, and its
// problems' (the instances). SuiteFromJson accepts exactly these, and `trajbench list
// spec-fields` prints them.
const std::vector<SpecObject>& SuiteObjects();

// The hash of the instances' labels, names and options, in order (16 hex digits).
std::string InstancesHash(const std::vector<SuiteInstance>& instances);

// Reads a suite; `source` prefixes every error. Throws InputError naming the field.
Suite SuiteFromJson(const nlohmann::json& json, const std::string& source);

// The names of the embedded suites, and their text.
std::vector<std::string> SuiteNames();
std::string_view SuiteText(const std::string& name);  // InputError naming the valid ones

// An embedded suite by name, or a suite file by path (anything with a '/' or ending in .json).
Suite LoadSuite(const std::string& name_or_path);

// Whether the file is a suite (a JSON object with a "suite" field), so that `trajbench run
// SUITE.json` takes it as `--suite SUITE.json`; false for anything else, which LoadSpec reports.
bool IsSuiteFile(const std::filesystem::path& path);

// "trajbench-v1@quick" -> the suite's name, or "" when `spec_name` is no suite's spec.
std::string SuiteOfSpecName(const std::string& spec_name);

// The algorithms of a suite's run, from `-a`'s arguments in order: the scale's own by label
// ("CRS2"), or any algorithm of `registries` as name, name:k=v,... or label=name:k=v,...
// (ParseAlgorithmArgument), which runs with the scale's trials and budget and `restart` (null:
// no restarts). A bare word that is neither a label of the scale nor an algorithm's name, a
// label given twice, and an added algorithm that takes a label of the scale's own are refused
// with the valid choices (InputError).
void SelectAlgorithms(ExperimentSpec& spec, const std::vector<std::string>& arguments,
                      const Registries& registries, const nlohmann::json& restart);

}  // namespace trajbench
