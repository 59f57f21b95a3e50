#include "trajbench/harness/archive.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/rng.h"
#include "trajbench/core/version.h"
#include "trajbench/harness/runner.h"
#include "trajbench/harness/suite.h"
#include "trajbench/problems/committed_reference.h"

namespace trajbench {
namespace detail {
// Set by harness/CMakeLists.txt: the source tree's experiments/archive and the installed one.
extern const char kSourceArchiveDir[];
extern const char kInstalledArchiveDir[];
}  // namespace detail
namespace {

constexpr const char* kPinsFile = "archive.json";
constexpr const char* kTrialsFile = "trials.jsonl.gz";

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read {}", path.string()));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw IoError(fmt::format("cannot write {}", path.string()));
}

// gzip at level 9; zlib's gzip header carries no time stamp, so the same text gives the same
// bytes.
void WriteGzip(const std::filesystem::path& path, const std::string& text) {
  gzFile file = gzopen(path.c_str(), "wb9");
  if (!file) throw IoError(fmt::format("cannot write {}", path.string()));
  std::size_t offset = 0;
  while (offset < text.size()) {
    const unsigned chunk =
        static_cast<unsigned>(std::min<std::size_t>(text.size() - offset, 1 << 24));
    if (gzwrite(file, text.data() + offset, chunk) != static_cast<int>(chunk)) {
      gzclose(file);
      throw IoError(fmt::format("cannot write {}", path.string()));
    }
    offset += chunk;
  }
  if (gzclose(file) != Z_OK) throw IoError(fmt::format("cannot write {}", path.string()));
}

// manifest.json and trials.jsonl.gz of `folder` in `dest` (created; a plain trials.jsonl there
// removed). The spec's order, so that a refreshed archive differs from the last only where
// results do.
void WriteFolder(const ResultFolder& folder, const std::filesystem::path& dest) {
  std::string text;
  for (const auto& problem : folder.problems) {
    for (const auto& algorithm : folder.algorithms) {
      for (const TrialRecord* record : folder.TrialsOf(problem, algorithm)) {
        text += ToJson(*record).dump();
        text += '\n';
      }
    }
  }
  std::filesystem::create_directories(dest);
  std::filesystem::remove(dest / "trials.jsonl");
  WriteText(dest / "manifest.json", folder.manifest.dump(2) + "\n");
  WriteGzip(dest / kTrialsFile, text);
}

// The reference the library holds now for the problem of spec entry `problem`, as the manifest
// would record it.
std::optional<ReferenceInfo> CommittedReferenceOf(const nlohmann::json& problem) {
  const auto reference =
      FindCommittedReference(problem.at("name").get<std::string>(), problem.at("options"));
  if (!reference) return std::nullopt;
  return ReferenceInfo{reference->lb,        reference->ub,           reference->gap,
                       reference->certified, reference->upper_method, reference->lower_method,
                       reference->source};
}

std::string ScaleName(const std::string& spec_name) {
  const auto at = spec_name.find('@');
  return at == std::string::npos ? "" : spec_name.substr(at + 1);
}

// The problems of a manifest's spec as compared: label, name, options.
nlohmann::json Instances(const ResultFolder& folder) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : folder.manifest.at("spec").at("problems")) {
    list.push_back(
        {{"label", p.at("label")}, {"name", p.at("name")}, {"options", p.at("options")}});
  }
  return list;
}

}  // namespace

nlohmann::json ToJson(const ArchivePins& pins) {
  return {{"suite", pins.suite},
          {"scale", pins.scale},
          {"suite_version", pins.suite_version},
          {"instances_hash", pins.instances_hash},
          {"references", pins.references},
          {"trajbench_version", pins.trajbench_version},
          {"git_commit", pins.git_commit},
          {"trials", pins.trials},
          {"budget", pins.budget},
          {"algorithms", pins.algorithms}};
}

ArchivePins ArchivePinsFromJson(const nlohmann::json& json, const std::string& where) {
  try {
    ArchivePins pins;
    pins.suite = json.at("suite").get<std::string>();
    pins.scale = json.at("scale").get<std::string>();
    pins.suite_version = json.at("suite_version").get<int>();
    pins.instances_hash = json.at("instances_hash").get<std::string>();
    pins.references = json.at("references").get<std::map<std::string, std::string>>();
    pins.trajbench_version = json.at("trajbench_version").get<std::string>();
    pins.git_commit = json.at("git_commit").get<std::string>();
    pins.trials = json.at("trials").get<int>();
    pins.budget = json.at("budget").get<std::int64_t>();
    pins.algorithms = json.at("algorithms").get<std::vector<std::string>>();
    return pins;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed archive pins: {}", where, e.what()));
  }
}

std::string ReferenceHash(const ReferenceInfo& r) {
  return fmt::format("{:016x}", StableHash(ToJson(r).dump()));
}

std::filesystem::path FindArchive(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  std::vector<std::filesystem::path> roots;
  if (const char* dir = std::getenv("TRAJBENCH_ARCHIVE_DIR"); dir && *dir) roots.emplace_back(dir);
  roots.emplace_back(detail::kSourceArchiveDir);
  roots.emplace_back(detail::kInstalledArchiveDir);
  std::error_code error;
  for (const auto& root : roots) {
    if (std::filesystem::exists(root / name / kPinsFile, error)) return root / name;
  }
  std::vector<std::string> looked;
  for (const auto& root : roots) looked.push_back(root.string());
  throw InputError(
      fmt::format("--archive {}: no such archive in {} (names are SUITE@SCALE, e.g. "
                  "trajbench-v1@full; or give an archive folder's path)",
                  name, fmt::join(looked, ", ")));
}

void PackArchive(const std::filesystem::path& run, const std::filesystem::path& dest) {
  const ResultFolder folder = LoadResultFolder(run);
  const std::string suite_name = SuiteOfSpecName(folder.info.spec_name);
  if (suite_name.empty()) {
    throw InputError(fmt::format("{}: spec '{}' is not a suite's run (trajbench run --suite)",
                                 run.string(), folder.info.spec_name));
  }
  if (!folder.complete()) {
    throw InputError(fmt::format("{}: not complete ({}); finish it with run --resume", run.string(),
                                 DescribeMissing(folder)));
  }
  const Suite suite = LoadSuite(suite_name);
  ArchivePins pins;
  pins.suite = suite.name;
  pins.scale = ScaleName(folder.info.spec_name);
  pins.suite_version = suite.version;
  pins.instances_hash = suite.instances_hash;
  const ExperimentSpec scale = suite.Spec(pins.scale);
  nlohmann::json expected = nlohmann::json::array();
  for (const auto& instance : suite.instances) {
    expected.push_back({{"label", instance.label}, {"name", instance.name}});
  }
  nlohmann::json found = nlohmann::json::array();
  for (const auto& p : folder.manifest.at("spec").at("problems"))
    found.push_back({{"label", p.at("label")}, {"name", p.at("name")}});
  if (found != expected) {
    throw InputError(fmt::format("{}: its instances are not {}'s", run.string(), suite.name));
  }
  for (const auto& p : folder.manifest.at("spec").at("problems")) {
    const std::string label = p.at("label").get<std::string>();
    const auto now = CommittedReferenceOf(p);
    const auto& info = folder.info.problem_info.at(label);
    if (now.has_value() != info.reference.has_value() ||
        (now && ReferenceHash(*now) != ReferenceHash(*info.reference))) {
      throw InputError(fmt::format(
          "{}: the reference of {} in its manifest is not the committed one; run it again",
          run.string(), label));
    }
    pins.references[label] = now ? ReferenceHash(*now) : "";
  }
  pins.trajbench_version = folder.info.trajbench_version;
  pins.git_commit = folder.info.git_commit;
  pins.trials = folder.info.trials;
  pins.budget = scale.budget;
  pins.algorithms = folder.algorithms;

  WriteFolder(folder, dest);
  WriteText(dest / kPinsFile, ToJson(pins).dump(2) + "\n");
}

std::vector<std::string> RepinArchive(const std::filesystem::path& dir) {
  const std::string where = (dir / kPinsFile).string();
  if (!std::filesystem::exists(dir / kPinsFile))
    throw InputError(fmt::format("{}: not an archive (no {})", dir.string(), kPinsFile));
  ArchivePins pins = ArchivePinsFromJson(ParseJson(ReadText(dir / kPinsFile), where), where);
  const ResultFolder folder = LoadResultFolder(dir);
  nlohmann::json manifest = folder.manifest;
  std::vector<std::string> changed;
  for (const auto& p : manifest.at("spec").at("problems")) {
    const std::string label = p.at("label").get<std::string>();
    const auto now = CommittedReferenceOf(p);
    const std::string hash = now ? ReferenceHash(*now) : "";
    if (pins.references[label] == hash) continue;
    changed.push_back(label);
    pins.references[label] = hash;
    nlohmann::json& info = manifest["problem_info"][label];
    if (now) {
      info["reference"] = ToJson(*now);
      info["best_known_value"] = now->ub;
    } else {
      info.erase("reference");
    }
  }
  if (changed.empty()) return changed;
  // The manifest first, each file whole or not at all (written beside, then renamed).
  for (const auto& [name, text] : {std::pair{std::string("manifest.json"), manifest.dump(2)},
                                   std::pair{std::string(kPinsFile), ToJson(pins).dump(2)}}) {
    const auto tmp = dir / (name + ".tmp");
    WriteText(tmp, text + "\n");
    std::filesystem::rename(tmp, dir / name);
  }
  return changed;
}

void WriteCombinedFolder(const ResultFolder& combined, const std::filesystem::path& dest) {
  WriteFolder(combined, dest);
}

Archive LoadArchive(const std::string& name) {
  const std::filesystem::path dir = FindArchive(name);
  const std::string where = (dir / kPinsFile).string();
  Archive archive;
  archive.pins = ArchivePinsFromJson(ParseJson(ReadText(dir / kPinsFile), where), where);
  archive.folder = LoadResultFolder(dir);
  const ArchivePins& pins = archive.pins;
  const ResultFolder& folder = archive.folder;
  if (folder.info.spec_name != pins.suite + "@" + pins.scale) {
    throw InputError(fmt::format("{}: pins {}@{}, its manifest is of {}", where, pins.suite,
                                 pins.scale, folder.info.spec_name));
  }
  const Suite suite = LoadSuite(pins.suite);
  if (suite.instances_hash != pins.instances_hash) {
    throw InputError(fmt::format(
        "{}: made on {}'s instances hash {}, and the installed suite's is {}: the archive is of "
        "another version of the suite; refresh it (make archive)",
        where, pins.suite, pins.instances_hash, suite.instances_hash));
  }
  for (const auto& p : folder.manifest.at("spec").at("problems")) {
    const std::string label = p.at("label").get<std::string>();
    const auto now = CommittedReferenceOf(p);
    const std::string hash = now ? ReferenceHash(*now) : "";
    const auto pinned = pins.references.find(label);
    if (pinned == pins.references.end() || pinned->second != hash) {
      throw InputError(fmt::format(
          "{}: the reference of {} is {} in the archive and {} in this build: the committed "
          "reference changed; refresh the archive (make archive)",
          where, label, pinned == pins.references.end() ? "absent" : pinned->second,
          hash.empty() ? "none" : hash));
    }
  }
  if (!folder.complete()) {
    throw InputError(
        fmt::format("{}: the archive is not complete ({})", where, DescribeMissing(folder)));
  }
  return archive;
}

std::string ComparabilityProblem(const ResultFolder& mine, const Archive& archive) {
  const ResultFolder& theirs = archive.folder;
  std::vector<std::string> differences;
  if (mine.info.spec_name != theirs.info.spec_name) {
    differences.push_back(fmt::format("the suite and scale are {}, the archive's {}",
                                      mine.info.spec_name, theirs.info.spec_name));
  }
  if (mine.info.trials != theirs.info.trials) {
    differences.push_back(fmt::format("{} trials per cell, the archive has {}", mine.info.trials,
                                      theirs.info.trials));
  }
  if (mine.info.seed != theirs.info.seed) {
    differences.push_back(
        fmt::format("master seed {}, the archive's {}", mine.info.seed, theirs.info.seed));
  }
  if (Instances(mine) != Instances(theirs)) {
    std::string which = "their number";
    const nlohmann::json a = Instances(mine), b = Instances(theirs);
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      if (a[i] != b[i]) {
        which = fmt::format("instance {} is {}, the archive's {}", i + 1, a[i].dump(), b[i].dump());
        break;
      }
    }
    differences.push_back(fmt::format("the instances differ ({})", which));
  } else {
    for (std::size_t i = 0; i < mine.info.budgets.size(); ++i) {
      if (mine.info.budgets[i] != theirs.info.budgets[i]) {
        differences.push_back(fmt::format("the budget on {} is {}, the archive's {}",
                                          mine.info.problems[i], mine.info.budgets[i],
                                          theirs.info.budgets[i]));
        break;
      }
    }
    for (const auto& label : mine.info.problems) {
      const auto& a = mine.info.problem_info.at(label).reference;
      const auto& b = theirs.info.problem_info.at(label).reference;
      if (a.has_value() != b.has_value() || (a && ReferenceHash(*a) != ReferenceHash(*b))) {
        differences.push_back(fmt::format("the reference of {} is {}, the archive's {}", label,
                                          a ? fmt::format("UB {}", a->ub) : std::string("none"),
                                          b ? fmt::format("UB {}", b->ub) : std::string("none")));
        break;
      }
    }
  }
  for (const auto& label : mine.algorithms) {
    if (std::find(theirs.algorithms.begin(), theirs.algorithms.end(), label) !=
        theirs.algorithms.end()) {
      differences.push_back(fmt::format(
          "the label '{}' is an archived algorithm's; run yours under another label", label));
    }
  }
  if (differences.empty()) return "";
  return fmt::format("{} cannot be reported with the archive {}@{}: {}", mine.path.string(),
                     archive.pins.suite, archive.pins.scale, fmt::join(differences, "; "));
}

ResultFolder CombineWithArchive(const ResultFolder& mine, const Archive& archive) {
  if (const std::string problem = ComparabilityProblem(mine, archive); !problem.empty()) {
    throw InputError(problem);
  }
  ResultFolder combined = archive.folder;
  combined.path = mine.path;
  nlohmann::json& algorithms = combined.manifest["spec"]["algorithms"];
  for (const auto& entry : mine.manifest.at("spec").at("algorithms")) algorithms.push_back(entry);
  combined.info = ManifestFromJson(combined.manifest, (mine.path / "manifest.json").string());
  combined.algorithms = combined.info.algorithms;
  combined.trials.insert(combined.trials.end(), mine.trials.begin(), mine.trials.end());
  combined.missing.insert(combined.missing.end(), mine.missing.begin(), mine.missing.end());
  return combined;
}

std::vector<ArchiveCell> ArchiveSample(const Archive& archive, bool every_cell) {
  const ResultFolder& folder = archive.folder;
  const int trials = folder.info.trials;
  std::vector<ArchiveCell> cells;
  const int problems = static_cast<int>(folder.problems.size());
  const int algorithms = static_cast<int>(folder.algorithms.size());
  if (every_cell) {
    for (int a = 0; a < algorithms; ++a) {
      for (int p = 0; p < problems; ++p)
        cells.push_back({folder.problems[p], folder.algorithms[a], (p + a) % trials});
    }
    return cells;
  }
  // Every instance and every algorithm at least once: instance p with algorithm p mod A, and
  // where there are more algorithms than instances, the rest on instances in turn.
  for (int i = 0; i < std::max(problems, algorithms); ++i) {
    const int p = i % problems;
    const int a = i % algorithms;
    cells.push_back({folder.problems[p], folder.algorithms[a], (p + a) % trials});
  }
  return cells;
}

ArchiveCheck CheckArchiveTrials(const Archive& archive, const Registries& registries,
                                const std::vector<ArchiveCell>& cells, int threads) {
  const ResultFolder& folder = archive.folder;
  ExperimentSpec spec = SpecFromJson(folder.manifest.at("spec"), "the archive's spec");
  spec.threads = threads;
  std::vector<TrialKey> keys;
  for (const auto& cell : cells) keys.emplace_back(cell.problem, cell.algorithm, cell.trial);
  ArchiveCheck check;
  {
    ExperimentSpec resolved = spec;
    resolved.Resolve(registries);
    if (SpecHash(resolved) != folder.info.spec_hash) {
      check.differences.push_back(fmt::format(
          "the archive's spec resolves to hash {} in this build, {} when it was made: an "
          "algorithm's or a problem's options changed",
          SpecHash(resolved), folder.info.spec_hash));
      return check;
    }
  }
  const std::vector<TrialRecord> rerun = RunTrials(spec, registries, keys);
  std::map<TrialKey, const TrialRecord*> archived;
  for (const auto& record : folder.trials)
    archived[{record.problem, record.algorithm, record.trial}] = &record;
  for (const TrialRecord& record : rerun) {
    ++check.rerun;
    const TrialKey key{record.problem, record.algorithm, record.trial};
    const auto it = archived.find(key);
    nlohmann::json now = ToJson(record), then = ToJson(*it->second);
    now.erase("wall_seconds");
    then.erase("wall_seconds");
    if (now == then) continue;
    std::vector<std::string> fields;
    for (const auto& [field, value] : then.items()) {
      if (!now.contains(field) || now[field] != value) fields.push_back(field);
    }
    for (const auto& [field, value] : now.items()) {
      if (!then.contains(field)) fields.push_back(field);
    }
    check.differences.push_back(fmt::format(
        "{} / {} trial {}: {} differ (best {} archived, {} now)", record.problem, record.algorithm,
        record.trial, fmt::join(fields, ", "), then.value("best_value", nlohmann::json()).dump(),
        now.value("best_value", nlohmann::json()).dump()));
  }
  return check;
}

}  // namespace trajbench
