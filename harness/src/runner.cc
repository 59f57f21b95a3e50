#include "trajbench/harness/runner.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "trajbench/core/error.h"
#include "trajbench/core/rng.h"
#include "trajbench/algorithms/staged.h"
#include "trajbench/core/version.h"
#include "trajbench/harness/progress.h"
#include "trajbench/problems/committed_reference.h"

namespace trajbench {
namespace {

// One trial to run: indices into the spec's problems and algorithms.
struct Task {
  std::size_t problem;
  std::size_t algorithm;
  int trial;
};

using TrialKey = std::tuple<std::string, std::string, int>;  // problem, algorithm, trial

std::vector<std::unique_ptr<Problem>> BuildProblems(const ExperimentSpec& spec,
                                                    const Registries& registries) {
  std::vector<std::unique_ptr<Problem>> problems;
  for (std::size_t i = 0; i < spec.problems.size(); ++i) {
    const auto& p = spec.problems[i];
    try {
      problems.push_back(registries.problems.Create(p.name, p.options));
    } catch (const InputError& e) {
      throw InputError(fmt::format("problems[{}] ({}): {}", i, p.label, e.what()));
    }
  }
  return problems;
}

// Sets each problem's budget from `spec.budget_from`'s own evaluation count there.
void ResolveBudgets(ExperimentSpec& spec, const std::vector<std::unique_ptr<Problem>>& problems,
                    const Registries& registries) {
  if (spec.budget_from.empty()) return;
  const auto& source = *std::find_if(spec.algorithms.begin(), spec.algorithms.end(),
                                     [&](const AlgorithmSpec& a) { return a.label == spec.budget_from; });
  for (std::size_t i = 0; i < spec.problems.size(); ++i) {
    const auto algorithm = CreateAlgorithm(registries, source, spec.problems[i].label);
    const auto count = algorithm->EvaluationsPerRun(problems[i]->dimension());
    if (!count) {
      throw InputError(fmt::format("budget_from: '{}' runs until its budget is spent and has no "
                                   "evaluation count of its own",
                                   spec.budget_from));
    }
    spec.problems[i].budget = *count;
  }
}

TrialRecord RunTrial(const ExperimentSpec& spec, const Problem& problem, const Registries& registries,
                     const Task& task, int threads, const std::atomic<bool>* stop) {
  const ProblemSpec& p = spec.problems[task.problem];
  const AlgorithmSpec& a = spec.algorithms[task.algorithm];
  TrialRecord record;
  record.problem = p.label;
  record.problem_name = p.name;
  record.algorithm = a.label;
  record.algorithm_name = a.name;
  record.options = a.OptionsFor(p.label);
  if (const auto staged = a.StagedFor(p.label)) {
    record.options["staged"] = {{"stages", staged->stages}, {"shrink", staged->shrink}};
  }
  record.trial = task.trial;
  record.seed = DeriveSeed(spec.seed, p.label, a.label, static_cast<std::uint64_t>(task.trial));
  Rng rng(record.seed);
  const auto algorithm = CreateAlgorithm(registries, a, p.label);
  record.result =
      algorithm->Run(problem, {.budget = spec.BudgetFor(p), .threads = threads, .stop = stop}, rng);
  record.feasible = !record.result.best_point.empty() && problem.IsFeasible(record.result.best_point);
  return record;
}

// Runs `tasks` on at most spec.threads cores: W trials at once, each evaluating its batches
// with spec.threads / W threads, so trial-level and population-level parallelism never
// oversubscribe. `sink` is called (serialised) with each finished trial; stopped ones are
// dropped. Returns whether the stop flag ended the run.
bool RunTasks(const ExperimentSpec& spec, const std::vector<std::unique_ptr<Problem>>& problems,
              const Registries& registries, const std::vector<Task>& tasks,
              const std::atomic<bool>* stop, const std::function<void(TrialRecord)>& sink) {
  if (tasks.empty()) return false;
  const int workers = std::min<int>(spec.threads, static_cast<int>(tasks.size()));
  const int threads_per_trial = std::max(1, spec.threads / workers);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopped{false};
  std::mutex sink_mutex;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) {
      if ((stop && stop->load()) || stopped.load()) {
        stopped = true;
        return;
      }
      try {
        TrialRecord record = RunTrial(spec, *problems[tasks[i].problem], registries, tasks[i],
                                      threads_per_trial, stop);
        if (record.result.termination == Termination::kStopped) {
          stopped = true;
          return;
        }
        std::lock_guard lock(sink_mutex);
        sink(std::move(record));
      } catch (...) {  // a broken invariant or an I/O error: stop everything and rethrow
        std::lock_guard lock(sink_mutex);
        if (!error) error = std::current_exception();
        stopped = true;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
  return stopped.load() || (stop && stop->load());
}

std::vector<Task> AllTasks(const ExperimentSpec& spec) {
  std::vector<Task> tasks;
  for (std::size_t p = 0; p < spec.problems.size(); ++p)
    for (std::size_t a = 0; a < spec.algorithms.size(); ++a)
      for (int t = 0; t < spec.trials; ++t) tasks.push_back({p, a, t});
  return tasks;
}

// The tasks of the algorithms labelled in `only` (all when empty).
std::vector<Task> ChosenTasks(const ExperimentSpec& spec, const std::vector<std::string>& only) {
  std::vector<std::string> labels;
  for (const auto& algorithm : spec.algorithms) labels.push_back(algorithm.label);
  for (const auto& label : only) {
    if (std::find(labels.begin(), labels.end(), label) == labels.end()) {
      throw InputError(fmt::format("no algorithm labelled '{}' in the spec; valid: {}", label,
                                   fmt::join(labels, ", ")));
    }
  }
  std::vector<Task> tasks;
  for (const Task& task : AllTasks(spec)) {
    if (only.empty() || std::find(only.begin(), only.end(),
                                  spec.algorithms[task.algorithm].label) != only.end()) {
      tasks.push_back(task);
    }
  }
  return tasks;
}

std::string NowUtc() {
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

nlohmann::json Manifest(const ExperimentSpec& spec,
                        const std::vector<std::unique_ptr<Problem>>& problems) {
  nlohmann::json problem_info = nlohmann::json::object();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& problem = *problems[i];
    nlohmann::json parameters = nlohmann::json::array();
    for (const auto& parameter : problem.Describe()) {
      parameters.push_back({{"name", parameter.name}, {"value", parameter.value},
                            {"unit", parameter.unit}, {"description", parameter.description}});
    }
    problem_info[spec.problems[i].label] = {
        {"name", spec.problems[i].name},
        {"dimension", problem.dimension()},
        {"lower", problem.bounds().lower},
        {"upper", problem.bounds().upper},
        {"best_known_value", problem.best_known_value() ? nlohmann::json(*problem.best_known_value())
                                                         : nlohmann::json(nullptr)},
        {"parameters", parameters},
    };
    // Issue #10: where a reference is committed for this exact instance, best_known_value is
    // its UB, and the manifest says where it came from.
    if (const auto reference =
            FindCommittedReference(spec.problems[i].name, spec.problems[i].options)) {
      problem_info[spec.problems[i].label]["reference"] = {
          {"lb", reference->lb},
          {"ub", reference->ub},
          {"gap", reference->gap},
          {"certified", reference->certified},
          {"upper_method", reference->upper_method},
          {"lower_method", reference->lower_method},
          {"source", reference->source},
      };
    }
  }
  return {
      {"schema_version", kResultSchemaVersion},
      {"trajbench_version", std::string(kVersion)},
      {"git_commit", std::string(kGitCommit)},
      {"compiler", fmt::format("{} {}",
#if defined(__clang__)
                               "clang",
#else
                               "gcc",
#endif
                               __VERSION__)},
      {"nlopt_version", std::string(kNloptVersion)},
      {"host", HostName()},
      {"started_at", NowUtc()},
      {"spec_hash", SpecHash(spec)},
      {"spec", ToJson(spec)},
      {"problem_info", problem_info},
  };
}

// Writes through a temporary file and a rename, so a reader never sees half a manifest.
void WriteJsonAtomically(const std::filesystem::path& path, const nlohmann::json& json) {
  const auto temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << json.dump(2) << '\n';
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", temporary));
  }
  std::filesystem::rename(temporary, path);
}

// Appends whole lines with one write() each on an O_APPEND descriptor: a killed process leaves
// every finished line intact and at most one line cut short, which readers skip.
class LineAppender {
 public:
  explicit LineAppender(const std::filesystem::path& path)
      : fd_(::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644)), path_(path) {
    if (fd_ < 0) {
      throw InputError(fmt::format("cannot open {} for writing: {}", path.string(), std::strerror(errno)));
    }
  }
  ~LineAppender() { ::close(fd_); }
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;

  void Append(std::string line) {
    line += '\n';
    const char* data = line.data();
    std::size_t left = line.size();
    while (left > 0) {
      const ssize_t written = ::write(fd_, data, left);
      if (written < 0 && errno == EINTR) continue;
      if (written < 0) {
        throw std::runtime_error(fmt::format("writing {}: {}", path_.string(), std::strerror(errno)));
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
  }

 private:
  int fd_;
  std::filesystem::path path_;
};

}  // namespace

std::unique_ptr<Algorithm> CreateAlgorithm(const Registries& registries, const AlgorithmSpec& spec,
                                           const std::string& problem) {
  auto algorithm = registries.algorithms.Create(spec.name, spec.OptionsFor(problem));
  if (const auto staged = spec.StagedFor(problem)) return MakeStaged(std::move(algorithm), *staged);
  return algorithm;
}

RunOutcome RunExperimentToFolder(ExperimentSpec spec, const Registries& registries,
                                 const std::filesystem::path& dir, const RunControl& control) {
  spec.Resolve(registries);
  const auto manifest_path = dir / "manifest.json";
  const auto trials_path = dir / "trials.jsonl";
  std::error_code ignored;
  const bool has_manifest = std::filesystem::exists(manifest_path, ignored);
  if (has_manifest && !control.resume) {
    throw InputError(fmt::format(
        "{} already holds results; pass --resume to finish its missing trials, or choose another "
        "folder (nothing was changed)",
        dir.string()));
  }
  const auto problems = BuildProblems(spec, registries);
  ResolveBudgets(spec, problems, registries);
  std::set<TrialKey> done;
  RunOutcome outcome;
  if (has_manifest) {
    const std::string hash = SpecHash(spec);
    nlohmann::json manifest;
    try {
      manifest = nlohmann::json::parse(std::ifstream(manifest_path));
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: cannot read: {}", manifest_path.string(), e.what()));
    }
    const std::string folder_hash = manifest.value("spec_hash", "");
    if (folder_hash != hash) {
      throw InputError(fmt::format("{} was written by another spec (spec hash {} there, {} now); "
                                   "resume refused, nothing was changed",
                                   dir.string(), folder_hash, hash));
    }
    const TrialFile file = ReadTrialFile(trials_path);
    if (file.had_partial_line) std::filesystem::resize_file(trials_path, file.valid_bytes);
    for (const auto& record : file.records) {
      done.insert({record.problem, record.algorithm, record.trial});
    }
  }

  const std::vector<Task> chosen = ChosenTasks(spec, control.only_algorithms);
  outcome.total = static_cast<int>(chosen.size());
  std::vector<Task> tasks;
  for (const Task& task : chosen) {
    if (!done.count({spec.problems[task.problem].label, spec.algorithms[task.algorithm].label,
                     task.trial})) {
      tasks.push_back(task);
    }
  }
  outcome.already_done = outcome.total - static_cast<int>(tasks.size());
  std::filesystem::create_directories(dir);
  if (!has_manifest) WriteJsonAtomically(manifest_path, Manifest(spec, problems));

  LineAppender appender(trials_path);
  ProgressDisplay progress(outcome.total, outcome.already_done, control.progress, !control.quiet);
  outcome.stopped = RunTasks(spec, problems, registries, tasks, control.stop, [&](TrialRecord record) {
    appender.Append(ToJson(record).dump());
    ++outcome.finished;
    if (record.result.termination == Termination::kFailed) ++outcome.failed;
    progress.Advance();
  });
  progress.Finish();
  return outcome;
}

std::vector<TrialRecord> RunExperiment(ExperimentSpec spec, const Registries& registries) {
  spec.Resolve(registries);
  const auto problems = BuildProblems(spec, registries);
  ResolveBudgets(spec, problems, registries);
  std::vector<TrialRecord> records;
  RunTasks(spec, problems, registries, AllTasks(spec), nullptr,
           [&](TrialRecord record) { records.push_back(std::move(record)); });
  // Trials finish in any order; sort into the spec's.
  const auto rank = [&](const TrialRecord& r) {
    std::size_t p = 0, a = 0;
    while (spec.problems[p].label != r.problem) ++p;
    while (spec.algorithms[a].label != r.algorithm) ++a;
    return std::make_tuple(p, a, r.trial);
  };
  std::sort(records.begin(), records.end(),
            [&](const TrialRecord& x, const TrialRecord& y) { return rank(x) < rank(y); });
  return records;
}

}  // namespace trajbench
