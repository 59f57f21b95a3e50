#include "trajbench/results/result_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>

#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/rng.h"

namespace trajbench {
namespace {

// Reads typed fields of one JSON object, with errors that say where:
// "out/x/manifest.json: spec.problems[1].budget: must be an integer".
class Fields {
 public:
  Fields(const nlohmann::json& json, std::string where) : json_(json), where_(std::move(where)) {
    if (!json_.is_object()) Fail("must be an object");
  }
  [[noreturn]] void Fail(const std::string& rule) const {
    throw InputError(fmt::format("{}: {}", where_, rule));
  }
  const nlohmann::json* Find(const char* key) const {
    const auto it = json_.find(key);
    return it == json_.end() ? nullptr : &*it;
  }
  const nlohmann::json& At(const char* key) const {
    const auto* value = Find(key);
    if (!value) Sub(key).Fail("missing");
    return *value;
  }
  Fields Object(const char* key) const { return Fields(At(key), Name(key)); }
  std::string String(const char* key, bool required = true) const {
    const auto* value = Find(key);
    if (!value && !required) return "";
    if (!value || !value->is_string()) Sub(key).Fail("must be a string");
    return value->get<std::string>();
  }
  std::int64_t Integer(const char* key, std::int64_t min, std::int64_t max) const {
    const auto& value = At(key);
    if (!value.is_number_integer() ||
        (value.is_number_unsigned() &&
         value.get<std::uint64_t>() > static_cast<std::uint64_t>(max)) ||
        value.get<std::int64_t>() < min || value.get<std::int64_t>() > max) {
      Sub(key).Fail(fmt::format("{} must be an integer in [{}, {}]", value.dump(), min, max));
    }
    return value.get<std::int64_t>();
  }
  std::uint64_t Unsigned(const char* key) const {
    const auto& value = At(key);
    if (!value.is_number_unsigned())
      Sub(key).Fail(fmt::format("{} must be an integer >= 0", value.dump()));
    return value.get<std::uint64_t>();
  }
  double Number(const char* key) const {
    const auto& value = At(key);
    if (!value.is_number()) Sub(key).Fail(fmt::format("{} must be a number", value.dump()));
    return value.get<double>();
  }
  bool Bool(const char* key) const {
    const auto& value = At(key);
    if (!value.is_boolean()) Sub(key).Fail(fmt::format("{} must be true or false", value.dump()));
    return value.get<bool>();
  }
  std::vector<double> Numbers(const char* key) const {
    const auto& value = At(key);
    if (!value.is_array()) Sub(key).Fail("must be a list of numbers");
    std::vector<double> numbers;
    for (const auto& x : value) {
      if (!x.is_number()) Sub(key).Fail(fmt::format("{} is not a number", x.dump()));
      numbers.push_back(x.get<double>());
    }
    return numbers;
  }
  const nlohmann::json& Array(const char* key) const {
    const auto& value = At(key);
    if (!value.is_array()) Sub(key).Fail("must be a list");
    return value;
  }
  std::string Name(const std::string& key) const { return where_ + "." + key; }
  Fields Sub(const std::string& key) const { return Fields(nlohmann::json::object(), Name(key)); }

 private:
  nlohmann::json json_;  // a copy: Sub() builds a placeholder object for error messages
  std::string where_;
};

ReferenceInfo ReferenceFromJson(const Fields& r) {
  ReferenceInfo reference;
  reference.lb = r.Number("lb");
  reference.ub = r.Number("ub");
  reference.gap = r.Number("gap");
  reference.certified = r.Bool("certified");
  reference.upper_method = r.String("upper_method", false);
  reference.lower_method = r.String("lower_method", false);
  reference.source = r.String("source", false);
  return reference;
}

ProblemInfo ProblemInfoFromJson(const Fields& p) {
  ProblemInfo info;
  info.name = p.String("name");
  info.dimension = static_cast<int>(p.Integer("dimension", 0, 1 << 30));
  info.lower = p.Numbers("lower");
  info.upper = p.Numbers("upper");
  for (const auto& [key, bound] : {std::pair{"lower", &info.lower}, {"upper", &info.upper}}) {
    if (static_cast<int>(bound->size()) != info.dimension) {
      p.Sub(key).Fail(
          fmt::format("{} numbers, but dimension is {}", bound->size(), info.dimension));
    }
  }
  if (const auto* best = p.Find("best_known_value"); best && !best->is_null()) {
    info.best_known_value = p.Number("best_known_value");
  }
  if (const auto* parameters = p.Find("parameters")) info.parameters = *parameters;
  if (const auto* reference = p.Find("reference"); reference && !reference->is_null()) {
    info.reference = ReferenceFromJson(p.Object("reference"));
  }
  return info;
}

// The record rules of results/FORMAT.md ("What a reader checks"), against one manifest. Every
// reader of a folder goes through LoadResultFolder, so this is the one place that decides which
// records are valid: Check returns "" for a valid record, else "field F: what is wrong".
class RecordRules {
 public:
  explicit RecordRules(const Manifest& m) : m_(m) {
    for (std::size_t i = 0; i < m.problems.size(); ++i) problem_index_[m.problems[i]] = i;
    for (std::size_t i = 0; i < m.algorithms.size(); ++i) algorithm_index_[m.algorithms[i]] = i;
  }

  std::string Check(const TrialRecord& r) const {
    const auto p = problem_index_.find(r.problem);
    if (p == problem_index_.end()) {
      return fmt::format("field problem: '{}' is not a problem label of the manifest's spec",
                         r.problem);
    }
    const auto a = algorithm_index_.find(r.algorithm);
    if (a == algorithm_index_.end()) {
      return fmt::format("field algorithm: '{}' is not an algorithm label of the manifest's spec",
                         r.algorithm);
    }
    if (r.problem_name != m_.problem_names[p->second]) {
      return fmt::format("field problem_name: '{}', but the manifest's problem '{}' is '{}'",
                         r.problem_name, r.problem, m_.problem_names[p->second]);
    }
    if (r.algorithm_name != m_.algorithm_names[a->second]) {
      return fmt::format("field algorithm_name: '{}', but the manifest's algorithm '{}' is '{}'",
                         r.algorithm_name, r.algorithm, m_.algorithm_names[a->second]);
    }
    if (r.trial < 0 || r.trial >= m_.trials) {
      return fmt::format("field trial: {} is outside the spec's trials 0..{}", r.trial,
                         m_.trials - 1);
    }
    const std::uint64_t seed =
        DeriveSeed(m_.seed, r.problem, r.algorithm, static_cast<std::uint64_t>(r.trial));
    if (r.seed != seed)
      return fmt::format("field seed: {} is not the trial's seed {}", r.seed, seed);
    const RunResult& result = r.result;
    const std::int64_t budget = m_.budgets[p->second];
    if (result.evaluations < 0 || result.evaluations > budget) {
      return fmt::format("field evaluations: {} must be in [0, {}] (the budget)",
                         result.evaluations, budget);
    }
    if (!(std::isfinite(result.wall_seconds) && result.wall_seconds >= 0)) {
      return fmt::format("field wall_seconds: {} must be a finite number >= 0",
                         result.wall_seconds);
    }
    // null (+inf) stands for "no point evaluated"; -inf or NaN is no cost a trial can find.
    if (std::isnan(result.best_value) || result.best_value == -kInfinity) {
      return fmt::format("field best_value: {} must be a finite number or null", result.best_value);
    }
    if (std::string broken = CheckFailure(r); !broken.empty()) return broken;
    if (std::string broken = CheckPoint(r); !broken.empty()) return broken;
    return CheckTrace(result);
  }

  // The record's place among the spec's (problem, algorithm, trial) triples, in the spec's
  // order; for a record that Check accepted.
  std::size_t TrialIndex(const TrialRecord& r) const {
    return (problem_index_.at(r.problem) * m_.algorithms.size() +
            algorithm_index_.at(r.algorithm)) *
               static_cast<std::size_t>(m_.trials) +
           static_cast<std::size_t>(r.trial);
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  // A failed trial says why; any other one evaluated a point and has no message.
  static std::string CheckFailure(const TrialRecord& r) {
    const RunResult& result = r.result;
    if (result.termination == Termination::kFailed) {
      if (result.message.empty()) return "field message: a failed trial must say why (it is empty)";
      return "";
    }
    if (!result.message.empty()) {
      return fmt::format(
          "field message: must be empty for a trial that did not fail "
          "(termination {})",
          ToString(result.termination));
    }
    if (result.evaluations < 1 || result.best_point.empty()) {
      return fmt::format(
          "field best_point: a trial that did not fail (termination {}) evaluated a point; "
          "only a failed trial may have none",
          ToString(result.termination));
    }
    return "";
  }

  // best_point is the point evaluated to best_value: the problem's dimension, finite, in the
  // box (the evaluator refuses every other point); empty only when no point was evaluated.
  std::string CheckPoint(const TrialRecord& r) const {
    const RunResult& result = r.result;
    if (result.best_point.empty()) {
      if (result.best_value != kInfinity) {
        return fmt::format(
            "field best_point: empty, but best_value is {}: a trial without a "
            "best point has best_value null",
            result.best_value);
      }
      return "";
    }
    if (result.evaluations < 1) {
      return "field best_point: a trial of 0 evaluations has no best point (must be [])";
    }
    const auto info = m_.problem_info.find(r.problem);
    const ProblemInfo* problem = info == m_.problem_info.end() ? nullptr : &info->second;
    if (problem && static_cast<int>(result.best_point.size()) != problem->dimension) {
      return fmt::format(
          "field best_point: {} coordinates, but the manifest's problem_info.{}.dimension is {}",
          result.best_point.size(), r.problem, problem->dimension);
    }
    for (std::size_t i = 0; i < result.best_point.size(); ++i) {
      const double x = result.best_point[i];
      if (!std::isfinite(x)) return fmt::format("field best_point[{}]: {} is not finite", i, x);
      if (problem && !(x >= problem->lower[i] && x <= problem->upper[i])) {
        return fmt::format("field best_point[{}]: {} is outside the box [{}, {}]", i, x,
                           problem->lower[i], problem->upper[i]);
      }
    }
    return "";
  }

  // The best-so-far value after each improvement: evaluations strictly increasing from 1 up to
  // the trial's, values finite and strictly decreasing.
  static std::string CheckTrace(const RunResult& result) {
    const auto& trace = result.trace;
    for (std::size_t i = 0; i < trace.size(); ++i) {
      const TracePoint& point = trace[i];
      const auto fail = [i](const std::string& what) {
        return fmt::format("field trace[{}]: {}", i, what);
      };
      if (point.evaluations < 1) {
        return fail(fmt::format("evaluations {} must be >= 1", point.evaluations));
      }
      if (point.evaluations > result.evaluations) {
        return fail(fmt::format("evaluations {} exceed the trial's evaluations {}",
                                point.evaluations, result.evaluations));
      }
      if (!std::isfinite(point.best_value)) {
        return fail(fmt::format("best value {} is not finite", point.best_value));
      }
      if (i > 0 && point.evaluations <= trace[i - 1].evaluations) {
        return fail(
            fmt::format("evaluations {} not after the previous point's {}: the trace "
                        "must be in increasing order",
                        point.evaluations, trace[i - 1].evaluations));
      }
      if (i > 0 && !(point.best_value < trace[i - 1].best_value)) {
        return fail(
            fmt::format("best value {} not below the previous point's {}: a trace "
                        "records only improvements",
                        point.best_value, trace[i - 1].best_value));
      }
    }
    return "";
  }

  const Manifest& m_;
  std::map<std::string, std::size_t> problem_index_, algorithm_index_;
};

std::string ErrnoText() { return std::strerror(errno); }

// The holder a lock file names, as "pid 123 on host h since 2026-...", or what is known.
std::string LockHolder(int fd) {
  std::string text(512, '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  if (n <= 0) return "another process";
  text.resize(static_cast<std::size_t>(n));
  try {
    const auto json = nlohmann::json::parse(text.substr(0, text.find('\n')));
    return fmt::format("pid {} on host {} since {}", json.at("pid").dump(),
                       json.at("host").get<std::string>(),
                       json.at("started_at").get<std::string>());
  } catch (const std::exception&) {
    return "another process";
  }
}

void WriteAll(int fd, const std::string& text, const std::filesystem::path& path) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) throw IoError(fmt::format("cannot write {}: {}", path.string(), ErrnoText()));
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

}  // namespace

namespace {

// `text` for a terminal: each byte that does not start a well-formed UTF-8 sequence as \xHH.
std::string EscapeInvalidUtf8(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead < 0x80           ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xe  ? 3
                               : (lead >> 3) == 0x1e ? 4
                                                     : 0;
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      valid = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    }
    if (valid && IsValidUtf8(text.substr(i, length))) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      out += fmt::format("\\x{:02X}", lead);
      ++i;
    }
  }
  return out;
}

}  // namespace

void RefuseNonUtf8Path(const std::filesystem::path& path, std::string_view what) {
  if (IsValidUtf8(path.native())) return;
  throw InputError(
      fmt::format("{} {} has a path that is not valid UTF-8 (bytes shown as \\xHH), "
                  "which the result files (JSON) cannot hold; rename or move it to "
                  "a UTF-8 path (nothing was read or written)",
                  what, EscapeInvalidUtf8(path.native())));
}

std::string UtcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::vector<const TrialRecord*> ResultFolder::TrialsOf(const std::string& problem,
                                                       const std::string& algorithm) const {
  std::vector<const TrialRecord*> cell;
  for (const auto& record : trials) {
    if (record.problem == problem && record.algorithm == algorithm) cell.push_back(&record);
  }
  std::sort(cell.begin(), cell.end(),
            [](const TrialRecord* a, const TrialRecord* b) { return a->trial < b->trial; });
  return cell;
}

TrialsByCell::TrialsByCell(const ResultFolder& folder) {
  // Consecutive records are mostly of one cell: the last cell found is tried first.
  std::vector<const TrialRecord*>* last = nullptr;
  const TrialRecord* last_record = nullptr;
  for (const auto& record : folder.trials) {
    if (!last || record.problem != last_record->problem ||
        record.algorithm != last_record->algorithm) {
      last = &cells_[{record.problem, record.algorithm}];
    }
    last->push_back(&record);
    last_record = &record;
  }
  // The same sort of the same sequence as TrialsOf, so the same order.
  for (auto& [key, cell] : cells_) {
    std::sort(cell.begin(), cell.end(),
              [](const TrialRecord* a, const TrialRecord* b) { return a->trial < b->trial; });
  }
}

const std::vector<const TrialRecord*>& TrialsByCell::Of(const std::string& problem,
                                                        const std::string& algorithm) const {
  const auto it = cells_.find({problem, algorithm});
  return it == cells_.end() ? none_ : it->second;
}

Manifest ManifestFromJson(const nlohmann::json& json, const std::string& where) {
  const Fields root(json, where);
  Manifest m;
  m.schema_version = static_cast<int>(root.Integer("schema_version", 1, 1 << 30));
  if (m.schema_version > kResultSchemaVersion) {
    throw InputError(fmt::format("{}: schema_version {} is newer than this trajbench reads ({})",
                                 where, m.schema_version, kResultSchemaVersion));
  }
  m.trajbench_version = root.String("trajbench_version", false);
  m.git_commit = root.String("git_commit", false);
  m.compiler = root.String("compiler", false);
  m.nlopt_version = root.String("nlopt_version", false);
  m.host = root.String("host", false);
  m.started_at = root.String("started_at", false);
  m.spec_hash = root.String("spec_hash");
  m.spec = root.At("spec");
  const Fields spec = root.Object("spec");
  m.spec_name = spec.String("name", false);
  m.seed = spec.Unsigned("seed");
  m.trials = static_cast<int>(spec.Integer("trials", 1, kMaxTrialsPerCell));
  const auto& problems = spec.Array("problems");
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Fields p(problems[i], spec.Name(fmt::format("problems[{}]", i)));
    m.problems.push_back(p.String("label"));
    m.problem_names.push_back(p.String("name"));
    m.budgets.push_back(p.Integer("budget", 1, std::numeric_limits<std::int64_t>::max()));
  }
  const auto& algorithms = spec.Array("algorithms");
  for (std::size_t i = 0; i < algorithms.size(); ++i) {
    const Fields a(algorithms[i], spec.Name(fmt::format("algorithms[{}]", i)));
    m.algorithms.push_back(a.String("label"));
    m.algorithm_names.push_back(a.String("name"));
  }
  for (const auto* labels : {&m.problems, &m.algorithms}) {
    std::set<std::string> seen;
    for (const auto& label : *labels) {
      if (!seen.insert(label).second) {
        throw InputError(fmt::format("{}: spec: label '{}' is used twice", where, label));
      }
    }
  }
  if (static_cast<std::int64_t>(m.trials) * static_cast<std::int64_t>(m.problems.size()) *
          static_cast<std::int64_t>(m.algorithms.size()) >
      kMaxTrialsPerSpec) {
    throw InputError(fmt::format("{}: spec: more than {} trials in all", where, kMaxTrialsPerSpec));
  }
  if (const auto* shard = root.Find("shard"); shard && !shard->is_null()) {
    const Fields s = root.Object("shard");
    const auto count = static_cast<int>(s.Integer("count", 1, std::numeric_limits<int>::max()));
    m.shard = Shard{static_cast<int>(s.Integer("index", 0, count - 1)), count};
  }
  if (const auto* info = root.Find("problem_info")) {
    const Fields all(*info, root.Name("problem_info"));
    for (const auto& [label, value] : info->items()) {
      m.problem_info[label] = ProblemInfoFromJson(Fields(value, all.Name(label)));
    }
  }
  return m;
}

ResultFolder LoadResultFolder(const std::filesystem::path& dir) {
  // The folder's path goes into JSON (report.json, compare --json, a merge's manifest), which
  // holds UTF-8 only: refused here, before any reader has written anything.
  RefuseNonUtf8Path(dir, "the result folder");
  ResultFolder folder;
  folder.path = dir;
  const auto manifest_path = dir / "manifest.json";
  std::error_code error;
  if (!std::filesystem::exists(manifest_path, error)) {
    throw InputError(
        fmt::format("{} is not a result folder: it has no manifest.json", dir.string()));
  }
  std::ifstream in(manifest_path);
  if (!in || std::filesystem::is_directory(manifest_path, error)) {
    throw IoError(fmt::format("cannot read {}", manifest_path.string()));
  }
  folder.manifest =
      ParseJson(std::string(std::istreambuf_iterator<char>(in), {}), manifest_path.string());
  folder.info = ManifestFromJson(folder.manifest, manifest_path.string());
  const Manifest& m = folder.info;
  folder.problems = m.problems;
  folder.algorithms = m.algorithms;
  for (const auto& [label, info] : m.problem_info) {
    if (info.best_known_value) folder.best_known[label] = *info.best_known_value;
  }

  const auto trials_path = dir / "trials.jsonl";
  TrialFile file = ReadTrialFile(trials_path);
  folder.valid_bytes = file.valid_bytes;
  folder.had_partial_line = file.had_partial_line;
  const RecordRules rules(m);
  // The line of each (problem, algorithm, trial) seen, 0 for none: one int per trial of the
  // spec (at most kMaxTrialsPerSpec), not a map node per record.
  const std::size_t algorithm_count = m.algorithms.size();
  const std::size_t cell_trials = static_cast<std::size_t>(m.trials);
  std::vector<int> first_line(m.problems.size() * algorithm_count * cell_trials, 0);
  for (std::size_t k = 0; k < file.records.size(); ++k) {
    const TrialRecord& r = file.records[k];
    std::string broken = rules.Check(r);
    int* line = nullptr;
    if (broken.empty()) {  // the problem, the algorithm and the trial are the spec's
      line = &first_line[rules.TrialIndex(r)];
      if (*line != 0) {
        broken = fmt::format(
            "field trial: appears twice (first at line {}); the folder was written by two runs "
            "at once and needs repair by hand",
            *line);
      }
    }
    if (!broken.empty()) {
      throw InputError(fmt::format("{} line {} (trial {} of {} / {}): {}", file.source.string(),
                                   file.lines[k], r.trial, r.problem, r.algorithm, broken));
    }
    *line = file.lines[k];
  }
  folder.trials = std::move(file.records);
  for (std::size_t p = 0; p < m.problems.size(); ++p) {
    for (std::size_t a = 0; a < algorithm_count; ++a) {
      for (std::size_t t = 0; t < cell_trials; ++t) {
        if (first_line[(p * algorithm_count + a) * cell_trials + t] == 0) {
          folder.missing.emplace_back(m.problems[p], m.algorithms[a], static_cast<int>(t));
        }
      }
    }
  }
  return folder;
}

std::string DescribeMissing(const ResultFolder& folder, std::size_t max_cells) {
  if (folder.missing.empty()) return "";
  // Runs of consecutive missing trials per cell: "GA / delta2d trials 3-9".
  std::vector<std::string> cells;
  std::size_t cell_count = 0;
  for (std::size_t i = 0; i < folder.missing.size();) {
    const auto& [problem, algorithm, first] = folder.missing[i];
    std::vector<std::string> ranges;
    std::size_t j = i;
    while (j < folder.missing.size() && std::get<0>(folder.missing[j]) == problem &&
           std::get<1>(folder.missing[j]) == algorithm) {
      std::size_t k = j;
      while (k + 1 < folder.missing.size() && std::get<0>(folder.missing[k + 1]) == problem &&
             std::get<1>(folder.missing[k + 1]) == algorithm &&
             std::get<2>(folder.missing[k + 1]) == std::get<2>(folder.missing[k]) + 1)
        ++k;
      const int from = std::get<2>(folder.missing[j]), to = std::get<2>(folder.missing[k]);
      ranges.push_back(from == to ? fmt::format("{}", from) : fmt::format("{}-{}", from, to));
      j = k + 1;
    }
    ++cell_count;
    if (cells.size() < max_cells) {
      cells.push_back(fmt::format("{} / {} trial{} {}", problem, algorithm, j - i > 1 ? "s" : "",
                                  fmt::join(ranges, ",")));
    }
    i = j;
  }
  std::string text =
      fmt::format("partial folder: {} of {} trials; missing: {}", folder.trials.size(),
                  folder.expected_trials(), fmt::join(cells, "; "));
  if (cell_count > cells.size())
    text += fmt::format("; and {} more cells", cell_count - cells.size());
  return text;
}

namespace {

[[noreturn]] void ThrowInUse(const std::filesystem::path& dir, const std::filesystem::path& lock,
                             const std::string& holder) {
  throw IoError(fmt::format("{} is in use by another trajbench run ({}; lock {}); wait for it "
                            "to finish or choose another folder (nothing was changed)",
                            dir.string(), holder, lock.string()));
}

}  // namespace

void RefuseIfLocked(const std::filesystem::path& dir) {
  const auto lock_path = dir / ResultWriter::kLockFile;
  const int fd = ::open(lock_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // no lock file, or none readable: the writer reports what is wrong
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    const std::string holder = LockHolder(fd);
    ::close(fd);
    ThrowInUse(dir, lock_path, holder);
  }
  ::close(fd);  // releases the shared lock
}

ResultWriter::ResultWriter(const std::filesystem::path& dir) : dir_(dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw IoError(fmt::format("cannot create the result folder {}: {}", dir.string(),
                              error ? error.message() : "it exists and is not a folder"));
  }
  const auto lock_path = dir / kLockFile;
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) {
    throw IoError(fmt::format("cannot write into {}: {}", dir.string(), ErrnoText()));
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int code = errno;
    const std::string holder = LockHolder(lock_fd_);
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (code == EWOULDBLOCK) ThrowInUse(dir, lock_path, holder);
    throw IoError(fmt::format("cannot lock {}: {}", lock_path.string(), std::strerror(code)));
  }
  // Ours now: say who holds it, for the message another run prints.
  const nlohmann::json holder = {
      {"pid", static_cast<long>(::getpid())}, {"host", HostName()}, {"started_at", UtcTimestamp()}};
  if (::ftruncate(lock_fd_, 0) != 0) {
    throw IoError(fmt::format("cannot write {}: {}", lock_path.string(), ErrnoText()));
  }
  WriteAll(lock_fd_, holder.dump() + "\n", lock_path);
}

ResultWriter::~ResultWriter() {
  if (trials_fd_ >= 0) ::close(trials_fd_);
  // Closing releases the lock. The file stays: removing it would let a third run lock a new
  // file while a second still waits on the old one.
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

bool ResultWriter::has_manifest() const {
  std::error_code error;
  return std::filesystem::exists(dir_ / "manifest.json", error);
}

bool ResultWriter::has_trials() const {
  std::error_code error;
  const auto size = std::filesystem::file_size(dir_ / "trials.jsonl", error);
  return !error && size > 0;
}

void ResultWriter::WriteManifest(const nlohmann::json& manifest) {
  const auto path = dir_ / "manifest.json";
  const auto temporary = dir_ / "manifest.json.tmp";
  const std::string text = manifest.dump(2) + '\n';  // before any file: dump() may throw
  std::error_code error;
  // Every way out but success leaves no temporary behind.
  const auto fail = [&](const std::string& why) {
    std::filesystem::remove(temporary, error);
    throw IoError(fmt::format("cannot write {}: {}", path.string(), why));
  };
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.flush();
    if (!out) fail(fmt::format("cannot write {}", temporary.string()));
  }
  std::filesystem::rename(temporary, path, error);
  if (error) fail(error.message());
}

void ResultWriter::OpenTrials(std::uintmax_t valid_bytes) {
  const auto path = dir_ / "trials.jsonl";
  std::error_code error;
  if (std::filesystem::exists(path, error) &&
      std::filesystem::file_size(path, error) > valid_bytes) {
    std::filesystem::resize_file(path, valid_bytes, error);
    if (error) throw IoError(fmt::format("cannot truncate {}: {}", path.string(), error.message()));
  }
  trials_fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (trials_fd_ < 0) {
    throw IoError(fmt::format("cannot open {} for writing: {}", path.string(), ErrnoText()));
  }
}

void ResultWriter::Append(const TrialRecord& record) {
  if (trials_fd_ < 0) throw std::logic_error("ResultWriter::Append before OpenTrials");
  // One write() on an O_APPEND descriptor: a killed process leaves every finished line intact
  // and at most one line cut short, which readers skip.
  WriteAll(trials_fd_, ToJson(record).dump() + "\n", dir_ / "trials.jsonl");
}

}  // namespace trajbench
