#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "trajbench/harness/registries.h"
#include "trajbench/results/result_folder.h"

namespace trajbench {

// The archive of a suite's scale: the result folder of every algorithm of the scale, kept so
// that a new algorithm is compared with them without running them again (as COCO's cocopp
// archives are). A folder of three files:
//
//   manifest.json      the run's manifest, as written
//   trials.jsonl.gz    its trials in the spec's order (problem, algorithm, trial), gzip'd; the
//                      readers open it directly (LoadResultFolder)
//   archive.json       what makes it valid (ArchivePins)
//
// It is installed with the package (share/trajbench/archive/<suite>@<scale>/) and rebuilt by
// `make archive`.

// archive.json.
struct ArchivePins {
  std::string suite, scale;  // "trajbench-v1", "full"
  int suite_version = 0;
  std::string instances_hash;  // the suite's (suite.h): the instances the archive ran
  // Per instance label: the hash of its committed reference (ReferenceHash), or "" for an
  // instance without one.
  std::map<std::string, std::string> references;
  std::string trajbench_version, git_commit;  // the build that ran it
  int trials = 0;
  std::int64_t budget = 0;
  std::vector<std::string> algorithms;  // labels, in the spec's order
};
nlohmann::json ToJson(const ArchivePins& pins);
ArchivePins ArchivePinsFromJson(const nlohmann::json& json, const std::string& where);

// 16 hex digits over the reference's bracket and provenance (lb, ub, gap, certified, methods,
// source): a refreshed reference changes it.
std::string ReferenceHash(const ReferenceInfo& reference);

// The folder of the archive `name` ("trajbench-v1@full"): the first of $TRAJBENCH_ARCHIVE_DIR,
// the source tree's experiments/archive and the installed share/trajbench/archive that holds
// it; `name` with a '/' is a folder's path. InputError naming where it looked.
std::filesystem::path FindArchive(const std::string& name);

// Packs the complete result folder `run` of a suite's scale into the archive folder `dest`
// (created or replaced): the three files above. InputError when `run` is not a complete
// suite run, or its instances or references are not the installed ones.
void PackArchive(const std::filesystem::path& run, const std::filesystem::path& dest);

// Writes the committed references into the archive folder `dir`'s manifest (each instance's
// problem_info reference and best_known_value) and its pins, after `make references` improved
// them: no trial depends on a reference, so trials.jsonl.gz stays as it is. Returns the labels
// whose reference changed. InputError when `dir` is not an archive.
std::vector<std::string> RepinArchive(const std::filesystem::path& dir);

// An archive, read and checked: its pins against its manifest, the installed suite's
// instances hash and the committed references. InputError naming the difference ("the
// archive's reference of d2-paper differs from the committed one: ...").
struct Archive {
  ArchivePins pins;
  ResultFolder folder;
};
Archive LoadArchive(const std::string& name);

// Why `mine` cannot be reported beside `archive` ("" when it can): another suite or scale,
// other trials, budgets, instances or references, or a label of the archive's. Each
// difference is named.
std::string ComparabilityProblem(const ResultFolder& mine, const Archive& archive);

// The archive's folder with `mine`'s algorithms and trials added after its own: what the
// report reads. Throws InputError with ComparabilityProblem's text.
ResultFolder CombineWithArchive(const ResultFolder& mine, const Archive& archive);

// Writes a combined folder (CombineWithArchive) as a result folder that the readers open:
// `dest`/manifest.json and trials.jsonl.gz, in the spec's order. The figures script reads it.
void WriteCombinedFolder(const ResultFolder& combined, const std::filesystem::path& dest);

// Re-runs trials of the archive and compares each with its record, bit for bit (everything but
// wall_seconds). `per_cell` trials of each (instance, algorithm) cell when `cells` is empty,
// else trial `t` of the given cells. Returns one line per trial that differs.
struct ArchiveCell {
  std::string problem, algorithm;
  int trial = 0;
};
struct ArchiveCheck {
  int rerun = 0;
  std::vector<std::string> differences;
};
ArchiveCheck CheckArchiveTrials(const Archive& archive, const Registries& registries,
                                const std::vector<ArchiveCell>& cells, int threads);
// The sample CI re-runs: trial (p + a) % trials of every (instance p, algorithm a) cell when
// `every_cell`, else max(instances, algorithms) cells that hold every instance and every
// algorithm at least once (cell i: instance i mod P, algorithm i mod A).
std::vector<ArchiveCell> ArchiveSample(const Archive& archive, bool every_cell);

}  // namespace trajbench
