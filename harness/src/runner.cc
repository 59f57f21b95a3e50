#include "trajbench/harness/runner.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <tuple>

#include "trajbench/algorithms/planning.h"
#include "trajbench/algorithms/restart.h"
#include "trajbench/algorithms/staged.h"
#include "trajbench/core/error.h"
#include "trajbench/core/json.h"
#include "trajbench/core/rng.h"
#include "trajbench/core/version.h"
#include "trajbench/harness/detail/mpi.h"
#include "trajbench/harness/detail/progress.h"
#include "trajbench/core/detail/enum_names.h"
#include "trial_process.h"
#include "trajbench/problems/committed_reference.h"

namespace trajbench {
namespace {

// One trial to run: indices into the spec's problems and algorithms.
struct Task {
  std::size_t problem;
  std::size_t algorithm;
  int trial;
};

// Refuses a spec whose task list would not fit in memory, before any work.
void CheckTrialCounts(const ExperimentSpec& spec) {
  if (spec.trials > kMaxTrialsPerCell) {
    throw InputError(fmt::format("trials = {}: must be <= {} per problem and algorithm",
                                 spec.trials, kMaxTrialsPerCell));
  }
  const std::int64_t total = static_cast<std::int64_t>(spec.trials) *
                             static_cast<std::int64_t>(spec.problems.size()) *
                             static_cast<std::int64_t>(spec.algorithms.size());
  if (total > kMaxTrialsPerSpec) {
    throw InputError(
        fmt::format("{} trials ({} problems x {} algorithms x {}): must be <= {} in all", total,
                    spec.problems.size(), spec.algorithms.size(), spec.trials, kMaxTrialsPerSpec));
  }
}

// What a run may do with the folder as it finds it.
void RefuseFolderState(const std::filesystem::path& dir, bool has_manifest, bool has_trials,
                       bool resume) {
  if (has_manifest && !resume) {
    throw InputError(fmt::format(
        "{} already holds results; pass --resume to finish its missing trials, or choose another "
        "folder (nothing was changed)",
        dir.string()));
  }
  if (!has_manifest && has_trials) {
    throw InputError(fmt::format(
        "{} holds trials.jsonl but no manifest.json: its trials cannot be checked against a "
        "spec; move them away or choose another folder (nothing was changed)",
        dir.string()));
  }
}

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

// Every algorithm's options checked against every problem and its budget, before the folder
// is touched: "algorithms[3] (CRS2) on problems[0] (delta2d): crs2.population = 1: ...".
void ValidateAgainstProblems(const ExperimentSpec& spec,
                             const std::vector<std::unique_ptr<Problem>>& problems,
                             const Registries& registries) {
  for (std::size_t a = 0; a < spec.algorithms.size(); ++a) {
    for (std::size_t p = 0; p < spec.problems.size(); ++p) {
      const auto& algorithm = spec.algorithms[a];
      try {
        const auto created = CreateAlgorithm(registries, algorithm, spec.problems[p].label);
        created->Validate(*problems[p]);
        created->ValidateBudget(*problems[p], spec.BudgetFor(spec.problems[p]));
      } catch (const InputError& e) {
        throw InputError(fmt::format("algorithms[{}] ({}) on problems[{}] ({}): {}", a,
                                     algorithm.label, p, spec.problems[p].label, e.what()));
      }
    }
  }
}

// Sets each problem's budget from `spec.budget_from`'s own evaluation count there.
void ResolveBudgets(ExperimentSpec& spec, const std::vector<std::unique_ptr<Problem>>& problems,
                    const Registries& registries) {
  if (spec.budget_from.empty()) return;
  const auto& source =
      *std::find_if(spec.algorithms.begin(), spec.algorithms.end(),
                    [&](const AlgorithmSpec& a) { return a.label == spec.budget_from; });
  for (std::size_t i = 0; i < spec.problems.size(); ++i) {
    const auto algorithm = CreateAlgorithm(registries, source, spec.problems[i].label);
    const auto count = algorithm->EvaluationsPerRun(problems[i]->dimension());
    if (!count) {
      throw InputError(
          fmt::format("budget_from: '{}' runs until its budget is spent and has no "
                      "evaluation count of its own",
                      spec.budget_from));
    }
    spec.problems[i].budget = *count;
  }
}

// Phase 1 of every run, on every rank alike: the spec resolved and its counts checked, then
// `before_build` (a refusal that must not wait for the build), then the problems built, the
// budgets resolved and the algorithms' options checked against the problems.
std::vector<std::unique_ptr<Problem>> PrepareRun(ExperimentSpec& spec, const Registries& registries,
                                                 const std::function<void()>& before_build = {}) {
  try {
    spec.Resolve(registries);
  } catch (const InputError& e) {
    // The registry's errors too ("algorithms[0] (es11): ..."), under the spec file's name.
    if (spec.source.empty() || std::string_view(e.what()).starts_with(spec.source)) throw;
    throw InputError(fmt::format("{}: {}", spec.source, e.what()));
  }
  CheckTrialCounts(spec);
  if (before_build) before_build();
  auto problems = BuildProblems(spec, registries);
  ResolveBudgets(spec, problems, registries);
  ValidateAgainstProblems(spec, problems, registries);
  return problems;
}

// A trial's record before it runs: its labels, options and seed.
TrialRecord NewRecord(const ExperimentSpec& spec, const Task& task) {
  const ProblemSpec& p = spec.problems[task.problem];
  const AlgorithmSpec& a = spec.algorithms[task.algorithm];
  TrialRecord record;
  record.problem = p.label;
  record.problem_name = p.name;
  record.algorithm = a.label;
  record.algorithm_name = a.name;
  record.options = a.OptionsFor(p.label);
  if (const auto staged = a.StagedFor(p.label); !staged.is_null())
    record.options["staged"] = staged;
  if (!a.restart.is_null()) record.options["restart"] = a.restart;
  record.trial = task.trial;
  record.seed = DeriveSeed(spec.seed, p.label, a.label, static_cast<std::uint64_t>(task.trial));
  return record;
}

TrialRecord RunTrial(const ExperimentSpec& spec, const Problem& problem,
                     const Registries& registries, const Task& task, int threads,
                     const std::atomic<bool>* stop) {
  const ProblemSpec& p = spec.problems[task.problem];
  TrialRecord record = NewRecord(spec, task);
  Rng rng(record.seed);
  const auto algorithm = CreateAlgorithm(registries, spec.algorithms[task.algorithm], p.label);
  record.result =
      algorithm->Run(problem, {.budget = spec.BudgetFor(p), .threads = threads, .stop = stop}, rng);
  record.restarts = RestartsOf(*algorithm);
  record.path = PlannedPathOf(*algorithm);
  record.feasible =
      !record.result.best_point.empty() && problem.IsFeasible(record.result.best_point);
  return record;
}

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// What the isolated trials of one run cost, gathered over its trial slots.
struct IsolationStats {
  std::mutex mutex;
  int isolated = 0;
  int worker_starts = 0;
  std::vector<double> overhead_seconds;
};

// A message from a worker on one line: newlines inside it would end the line early.
std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// One trial slot's worker process, started on the first isolated trial and again after one
// that died. The protocol, one line each way: the runner sends "spec HASH JSON" once, the
// worker answers "ready"; then for each trial "trial P A T THREADS", answered by "begin" once
// the problem is built and "record SECONDS JSON" at its end ("error MESSAGE" for a fault of
// the worker itself, which ends the run).
class IsolatedSlot {
 public:
  IsolatedSlot(const IsolationControl& control, const std::string& spec_line)
      : control_(control), spec_line_(spec_line) {}

  // The trial's record (failed with the reason when its process died or ran out of time), or
  // nothing when `stop` ended it: an interrupted trial is never a result.
  std::optional<TrialRecord> Run(const ExperimentSpec& spec, const Task& task, int threads,
                                 const std::atomic<bool>* stop, IsolationStats& stats) {
    using Status = detail::LineChannel::Status;
    std::string line;
    if (!process_) {
      process_.emplace(control_.worker_command, control_.worker_environment);
      {
        std::lock_guard lock(stats.mutex);
        ++stats.worker_starts;
      }
      const bool sent = process_->channel().Send(spec_line_);
      const Status status =
          sent ? process_->channel().Receive(line, StartupDeadline(), stop) : Status::kClosed;
      if (status == Status::kStopped) {
        process_.reset();
        return std::nullopt;
      }
      if (status != Status::kLine || line != "ready") {
        const std::string why =
            status == Status::kLine && line.starts_with("error ") ? line.substr(6)
            : status == Status::kTimedOut
                ? fmt::format("it was not ready within {} s and was killed",
                              control_.startup_timeout)
                : "it " + process_->Reap();
        process_.reset();
        // What keeps a worker from starting is what it loads: a plugin, the spec's problems.
        throw InputError(fmt::format("the trial worker ({}) did not start: {}",
                                     fmt::join(control_.worker_command, " "), why));
      }
    }
    {
      std::lock_guard lock(stats.mutex);
      ++stats.isolated;
    }
    detail::LineChannel& channel = process_->channel();
    const auto sent = Clock::now();
    auto began = sent;
    const auto failed = [&](const std::string& reason) {
      TrialRecord record = NewRecord(spec, task);
      record.feasible = false;
      record.result.termination = Termination::kFailed;
      record.result.best_value = std::numeric_limits<double>::infinity();
      record.result.wall_seconds = SecondsSince(began);
      record.result.message = "isolated trial: " + reason;
      return record;
    };
    Status status = Status::kClosed;
    if (channel.Send(fmt::format("trial {} {} {} {}", task.problem, task.algorithm, task.trial,
                                 threads))) {
      status = channel.Receive(line, StartupDeadline(), stop);
      if (status == Status::kTimedOut) {
        process_.reset();
        return failed(fmt::format("its problem was not ready within {} s; its process was killed",
                                  control_.startup_timeout));
      }
      if (status == Status::kLine && line == "begin") {
        began = Clock::now();
        std::optional<Clock::time_point> deadline;
        if (control_.trial_timeout > 0) {
          deadline = began + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(control_.trial_timeout));
        }
        status = channel.Receive(line, deadline, stop);
      }
    }
    switch (status) {
      case Status::kStopped:
        process_.reset();  // killed with its group at once
        return std::nullopt;
      case Status::kTimedOut: {
        process_.reset();
        return failed(fmt::format("the time limit of {} s was exceeded; its process was killed",
                                  control_.trial_timeout));
      }
      case Status::kClosed: {
        const std::string how = process_->Reap();
        process_.reset();
        return failed(fmt::format("its process {} before the trial ended", how));
      }
      case Status::kLine:
        break;
    }
    if (line.starts_with("error ")) {
      process_.reset();
      throw std::runtime_error("trial worker: " + line.substr(6));
    }
    const auto space = line.find(' ', 7);
    if (!line.starts_with("record ") || space == std::string::npos) {
      process_.reset();
      throw std::runtime_error(fmt::format("trial worker: unexpected reply \"{}\"",
                                           line.substr(0, 80)));
    }
    const double trial_seconds = std::strtod(line.c_str() + 7, nullptr);
    TrialRecord record =
        TrialRecordFromJson(ParseJson(std::string_view(line).substr(space + 1), "a trial worker's record"));
    std::lock_guard lock(stats.mutex);
    stats.overhead_seconds.push_back(SecondsSince(sent) - trial_seconds);
    return record;
  }

 private:
  Clock::time_point StartupDeadline() const {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(control_.startup_timeout));
  }

  const IsolationControl& control_;
  const std::string& spec_line_;
  std::optional<detail::WorkerProcess> process_;
};

bool ShouldIsolate(const IsolationControl& control, const ExperimentSpec& spec, const Task& task) {
  switch (control.mode) {
    case Isolation::kAlways:
      return true;
    case Isolation::kNever:
      return false;
    case Isolation::kAuto:
      return control.contained_algorithms.count(spec.algorithms[task.algorithm].name) > 0 ||
             control.contained_problems.count(spec.problems[task.problem].name) > 0;
  }
  return false;
}

// A budget below an algorithm's own evaluation count (GWO's schedule, the GA's generations)
// ends every run before its schedule does: GWO's `a` never decays to 0. Legitimate (an
// anytime study), but rarely meant, so said once per algorithm and problem.
void WarnOfCutSchedules(const ExperimentSpec& spec,
                        const std::vector<std::unique_ptr<Problem>>& problems,
                        const Registries& registries, std::FILE* out) {
  for (const auto& algorithm : spec.algorithms) {
    for (std::size_t p = 0; p < spec.problems.size(); ++p) {
      const auto created = CreateAlgorithm(registries, algorithm, spec.problems[p].label);
      const auto own = created->EvaluationsPerRun(problems[p]->dimension());
      const std::int64_t budget = spec.BudgetFor(spec.problems[p]);
      if (!own || *own <= budget) continue;
      fmt::print(out,
                 "warning: {} on {}: its schedule takes {} evaluations, the budget of {} ends it "
                 "at {:.1f}% of that (set --budget {} or the algorithm's own counts to run it "
                 "whole)\n",
                 algorithm.label, spec.problems[p].label, *own, budget,
                 100.0 * static_cast<double>(budget) / static_cast<double>(*own), *own);
    }
  }
}

// A trial's expected cost: budget x dimension (evaluations, each linear in the dimension).
double ExpectedCost(const ExperimentSpec& spec,
                    const std::vector<std::unique_ptr<Problem>>& problems, const Task& task) {
  return static_cast<double>(spec.BudgetFor(spec.problems[task.problem])) *
         problems[task.problem]->dimension();
}

// Indices of `tasks`, the longest expected first (ties keep the spec's order), so that the last
// ones to finish are short and no core idles at the end while one long trial runs alone. The
// order changes nothing else: each trial's seed is its own, and records are keyed.
std::vector<std::size_t> LongestFirst(const ExperimentSpec& spec,
                                      const std::vector<std::unique_ptr<Problem>>& problems,
                                      const std::vector<Task>& tasks) {
  std::vector<double> cost(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) cost[i] = ExpectedCost(spec, problems, tasks[i]);
  std::vector<std::size_t> order(tasks.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return cost[x] > cost[y]; });
  return order;
}

// Runs `tasks` on at most spec.threads cores: W trials at once, each evaluating its batches
// with spec.threads / W threads, so trial-level and population-level parallelism never
// oversubscribe. Trials that `isolation` isolates run in each slot's worker process. `sink` is
// called (serialised) with each finished trial; stopped ones are dropped. Returns whether the
// stop flag ended the run.
bool RunTasks(const ExperimentSpec& spec, const std::vector<std::unique_ptr<Problem>>& problems,
              const Registries& registries, const std::vector<Task>& tasks,
              const std::atomic<bool>* stop, const std::function<void(TrialRecord)>& sink,
              const IsolationControl& isolation = {}, IsolationStats* stats = nullptr) {
  if (tasks.empty()) return false;
  const std::vector<std::size_t> order = LongestFirst(spec, problems, tasks);
  const int workers = std::min<int>(spec.threads, static_cast<int>(tasks.size()));
  const int threads_per_trial = std::max(1, spec.threads / workers);
  bool any_isolated = false;
  for (const Task& task : tasks) any_isolated = any_isolated || ShouldIsolate(isolation, spec, task);
  if (any_isolated && isolation.worker_command.empty()) {
    throw InputError("isolated trials need a worker program (IsolationControl::worker_command)");
  }
  const std::string spec_line =
      any_isolated ? fmt::format("spec {} {}", SpecHash(spec), ToJson(spec).dump()) : "";
  IsolationStats unused_stats;
  IsolationStats& isolation_stats = stats ? *stats : unused_stats;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopped{false};
  std::mutex sink_mutex;
  std::exception_ptr error;
  const auto work = [&] {
    // Destroyed (its worker killed and reaped) before this thread ends, as the worker's
    // parent-death signal requires.
    std::optional<IsolatedSlot> slot;
    for (std::size_t n = next++; n < tasks.size(); n = next++) {
      if ((stop && stop->load()) || stopped.load()) {
        stopped = true;
        return;
      }
      const Task& task = tasks[order[n]];
      try {
        std::optional<TrialRecord> record;
        if (ShouldIsolate(isolation, spec, task)) {
          if (!slot) slot.emplace(isolation, spec_line);
          record = slot->Run(spec, task, threads_per_trial, stop, isolation_stats);
        } else {
          record =
              RunTrial(spec, *problems[task.problem], registries, task, threads_per_trial, stop);
        }
        if (!record || record->result.termination == Termination::kStopped) {
          stopped = true;
          return;
        }
        std::lock_guard lock(sink_mutex);
        sink(std::move(*record));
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
    if (only.empty() ||
        std::find(only.begin(), only.end(), spec.algorithms[task.algorithm].label) != only.end()) {
      tasks.push_back(task);
    }
  }
  return tasks;
}

nlohmann::json PluginsJson(const std::vector<PluginRecord>& plugins) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& plugin : plugins) {
    list.push_back({{"name", plugin.name}, {"path", plugin.path}, {"sha256", plugin.sha256}});
  }
  return list;
}

nlohmann::json ManifestJson(const ExperimentSpec& spec,
                            const std::vector<std::unique_ptr<Problem>>& problems,
                            const std::vector<PluginRecord>& plugins) {
  nlohmann::json problem_info = nlohmann::json::object();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Problem& problem = *problems[i];
    const nlohmann::json parameters = ToJson(problem.Describe());
    problem_info[spec.problems[i].label] = {
        {"name", spec.problems[i].name},
        {"dimension", problem.dimension()},
        {"lower", problem.bounds().lower},
        {"upper", problem.bounds().upper},
        {"best_known_value", problem.best_known_value()
                                 ? nlohmann::json(*problem.best_known_value())
                                 : nlohmann::json(nullptr)},
        {"parameters", parameters},
    };
    // Where a reference is committed for this exact instance, best_known_value is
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
  nlohmann::json manifest = {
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
      {"started_at", UtcTimestamp()},
      {"spec_hash", SpecHash(spec)},
      {"spec", ToJson(spec)},
      {"problem_info", problem_info},
  };
  // Only when some ran, so that a folder of the built-ins reads as it always did.
  if (!plugins.empty()) manifest["plugins"] = PluginsJson(plugins);
  return manifest;
}

std::string DescribeShard(const std::optional<Shard>& shard) {
  return shard ? fmt::format("as shard {}/{}", shard->index, shard->count) : "unsharded";
}

// The tasks of `chosen` in `shard` (all without one). The assignment is over the whole spec's
// trials, so it is the same whatever --only or --resume leave to run.
std::vector<Task> OfShard(const ExperimentSpec& spec,
                          const std::vector<std::unique_ptr<Problem>>& problems,
                          const std::vector<Task>& chosen, const std::optional<Shard>& shard) {
  if (!shard) return chosen;
  const std::vector<Task> all = AllTasks(spec);
  std::vector<double> cost(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) cost[i] = ExpectedCost(spec, problems, all[i]);
  const std::vector<int> assigned = AssignShards(cost, shard->count);
  std::vector<Task> mine;
  for (const Task& task : chosen) {
    // AllTasks' order: problem, then algorithm, then trial.
    const std::size_t index = (task.problem * spec.algorithms.size() + task.algorithm) *
                                  static_cast<std::size_t>(spec.trials) +
                              static_cast<std::size_t>(task.trial);
    if (assigned[index] == shard->index) mine.push_back(task);
  }
  return mine;
}

// A worker rank of an mpirun launch: the same phase 1 as rank 0, then trials on request.
RunOutcome ServeAsWorker(ExperimentSpec spec, const Registries& registries,
                         const RunControl& control) {
  std::vector<std::unique_ptr<Problem>> problems;
  std::exception_ptr error;
  try {
    problems = PrepareRun(spec, registries);
  } catch (...) {
    error = std::current_exception();
  }
  const std::string hash = error ? std::string() : SpecHash(spec);
  const std::string root_hash = mpi::Broadcast(hash);
  if (!error && !root_hash.empty() && root_hash != hash) {
    error = std::make_exception_ptr(InputError(fmt::format(
        "spec hash {} here, {} on rank 0: every rank must run the same spec with the same "
        "trajbench build",
        hash, root_hash)));
  }
  mpi::Agree(error);
  mpi::Agree(nullptr);  // rank 0's folder
  std::atomic<bool> trial_stop{false};
  mpi::Serve([&](const mpi::WireTask& wire) {
    mpi::TaskReply reply;
    try {
      if (wire.problem < 0 || static_cast<std::size_t>(wire.problem) >= problems.size() ||
          wire.algorithm < 0 ||
          static_cast<std::size_t>(wire.algorithm) >= spec.algorithms.size() || wire.trial < 0 ||
          wire.trial >= spec.trials) {
        throw std::runtime_error(fmt::format("task ({}, {}, {}) is not in the spec", wire.problem,
                                             wire.algorithm, wire.trial));
      }
      const Task task{static_cast<std::size_t>(wire.problem),
                      static_cast<std::size_t>(wire.algorithm), static_cast<int>(wire.trial)};
      const auto start = std::chrono::steady_clock::now();
      const TrialRecord record =
          RunTrial(spec, *problems[task.problem], registries, task, spec.threads, &trial_stop);
      reply.trial_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (record.result.termination == Termination::kStopped) {
        reply.status = mpi::TaskReply::kStopped;
        // Stopped by this rank's own signal: rank 0 exits with its code.
        if (control.stop && control.stop->load() && control.stop_exit_code) {
          reply.payload = std::to_string(control.stop_exit_code());
        }
      } else {
        const auto serialise = std::chrono::steady_clock::now();
        reply.payload = ToJson(record).dump();
        reply.serialise_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - serialise).count();
      }
    } catch (const InputError& e) {
      reply = {mpi::TaskReply::kInputError, e.what(), 0.0};
    } catch (const IoError& e) {
      reply = {mpi::TaskReply::kIoError, e.what(), 0.0};
    } catch (const std::exception& e) {
      reply = {mpi::TaskReply::kFailed, e.what(), 0.0};
    }
    return reply;
  }, &trial_stop, control.stop);
  RunOutcome outcome;
  outcome.reporter = false;
  outcome.stopped = trial_stop.load() || (control.stop && control.stop->load());
  return outcome;
}

constexpr auto kIsolationNames = detail::EnumNames<Isolation>("auto", "always", "never");

}  // namespace

std::string_view ToString(Isolation isolation) { return kIsolationNames.NameOf(isolation); }

Isolation IsolationFromString(std::string_view text) {
  if (const auto isolation = kIsolationNames.ValueOf(text)) return *isolation;
  throw InputError(
      fmt::format("isolate = '{}': must be one of {}", text, kIsolationNames.NameList()));
}

int ServeTrialWorker(const Registries& registries, int fd) {
  using Status = detail::LineChannel::Status;
  detail::LineChannel channel(fd);
  std::string line;
  if (channel.Receive(line) != Status::kLine || !line.starts_with("spec ")) return kExitInternalError;
  ExperimentSpec spec;
  try {
    const auto space = line.find(' ', 5);
    if (space == std::string::npos) throw std::runtime_error("a spec line without its hash");
    const std::string hash = line.substr(5, space - 5);
    spec = SpecFromJson(ParseJson(std::string_view(line).substr(space + 1), "the runner's spec"),
                        "the runner's spec");
    spec.Resolve(registries);
    if (SpecHash(spec) != hash) {
      throw std::runtime_error(fmt::format(
          "spec hash {} here, {} in the runner: the worker program must have the runner's "
          "algorithms and plugins",
          SpecHash(spec), hash));
    }
  } catch (const std::exception& e) {
    channel.Send("error " + OneLine(e.what()));
    return kExitInternalError;
  }
  if (!channel.Send("ready")) return kExitInternalError;
  std::vector<std::unique_ptr<Problem>> problems(spec.problems.size());
  while (channel.Receive(line) == Status::kLine) {
    std::size_t problem = 0, algorithm = 0;
    int trial = 0, threads = 0;
    if (std::sscanf(line.c_str(), "trial %zu %zu %d %d", &problem, &algorithm, &trial,
                    &threads) != 4 ||
        problem >= spec.problems.size() || algorithm >= spec.algorithms.size() || trial < 0 ||
        trial >= spec.trials || threads < 1) {
      channel.Send(fmt::format("error request \"{}\" is not a trial of the spec",
                               line.substr(0, 80)));
      return kExitInternalError;
    }
    try {
      if (!problems[problem]) {
        const ProblemSpec& p = spec.problems[problem];
        problems[problem] = registries.problems.Create(p.name, p.options);
      }
      if (!channel.Send("begin")) return kExitInternalError;
      const auto start = Clock::now();
      const TrialRecord record = RunTrial(spec, *problems[problem], registries,
                                          {problem, algorithm, trial}, threads, nullptr);
      const double seconds = SecondsSince(start);
      if (!channel.Send(fmt::format("record {} {}", seconds, ToJson(record).dump()))) {
        return kExitInternalError;
      }
    } catch (const std::exception& e) {
      channel.Send("error " + OneLine(e.what()));
      return kExitInternalError;
    }
  }
  return 0;
}

std::unique_ptr<Algorithm> CreateAlgorithm(const Registries& registries, const AlgorithmSpec& spec,
                                           const std::string& problem) {
  const nlohmann::json staged = spec.StagedFor(problem);
  const auto create = [&registries, name = spec.name, staged](const nlohmann::json& options) {
    auto algorithm = registries.algorithms.Create(name, options);
    if (!staged.is_null()) {
      return MakeStaged(std::move(algorithm), StagedOptionsFromJson(staged));
    }
    return algorithm;
  };
  const nlohmann::json options = spec.OptionsFor(problem);
  if (spec.restart.is_null()) return create(options);
  const RestartOptions restart = RestartOptionsFromJson(spec.restart);
  // The factory outlives this call (the wrapper builds each restart's run when it starts).
  return MakeRestarting(
      [create, options, restart](int k, std::int64_t remaining) {
        nlohmann::json grown = options;
        if (k > 0 && restart.population_factor != 1.0) {
          const auto base = options.at("population").get<std::int64_t>();
          grown["population"] =
              RestartPopulation(base, restart.population_factor, k, std::max(base, remaining));
        }
        return create(grown);
      },
      restart);
}

RunOutcome RunExperimentToFolder(ExperimentSpec spec, const Registries& registries,
                                 const std::filesystem::path& dir, const RunControl& control) {
  if (mpi::Active() && mpi::Rank() != 0) return ServeAsWorker(std::move(spec), registries, control);
  const bool distributed = mpi::Active();
  const auto manifest_path = dir / "manifest.json";
  const auto trials_path = dir / "trials.jsonl";
  std::vector<std::unique_ptr<Problem>> problems;
  // Phase 1, on every rank alike: the spec and its problems.
  std::exception_ptr error;
  try {
    problems = PrepareRun(spec, registries, [&] {
      // A first look without the lock, so a refused run leaves no lock file behind; the
      // writer looks again once it holds the lock.
      std::error_code ignored;
      RefuseIfLocked(dir);  // in use is said first: its contents may be half written
      RefuseFolderState(dir, std::filesystem::exists(manifest_path, ignored),
                        std::filesystem::exists(trials_path, ignored) &&
                            std::filesystem::file_size(trials_path, ignored) > 0,
                        control.resume);
    });
  } catch (...) {
    error = std::current_exception();
  }
  if (distributed) mpi::Broadcast(error ? std::string() : SpecHash(spec));
  mpi::Agree(error);

  // Phase 2, on rank 0 alone: the folder.
  std::optional<ResultWriter> writer;
  std::vector<Task> tasks;
  RunOutcome outcome;
  try {
    writer.emplace(dir);  // creates the folder and holds its lock until the run ends
    const bool has_manifest = writer->has_manifest();
    RefuseFolderState(dir, has_manifest, writer->has_trials(), control.resume);
    std::set<TrialKey> done;
    std::uintmax_t valid_bytes = 0;
    if (has_manifest) {
      // Validated: a folder with duplicates, foreign labels or impossible counts is refused.
      const ResultFolder folder = LoadResultFolder(dir);
      const std::string hash = SpecHash(spec);
      if (folder.info.spec_hash != hash) {
        throw InputError(
            fmt::format("{} was written by another spec (spec hash {} there, {} now); "
                        "resume refused, nothing was changed",
                        dir.string(), folder.info.spec_hash, hash));
      }
      const nlohmann::json then = folder.manifest.value("plugins", nlohmann::json::array());
      if (then != PluginsJson(control.plugins) && control.progress) {
        fmt::print(control.progress, "note: {} was started with plugins {} and resumes with {}\n",
                   dir.string(), then.dump(), PluginsJson(control.plugins).dump());
      }
      if (folder.info.shard != control.shard) {
        throw InputError(fmt::format(
            "{} was written {}, and this run is {}; resume with the same --shard, or merge the "
            "shards first (nothing was changed)",
            dir.string(), DescribeShard(folder.info.shard), DescribeShard(control.shard)));
      }
      for (const auto& record : folder.trials) {
        done.insert({record.problem, record.algorithm, record.trial});
      }
      valid_bytes = folder.valid_bytes;
    }
    const std::vector<Task> chosen =
        OfShard(spec, problems, ChosenTasks(spec, control.only_algorithms), control.shard);
    outcome.total = static_cast<int>(chosen.size());
    for (const Task& task : chosen) {
      if (!done.count({spec.problems[task.problem].label, spec.algorithms[task.algorithm].label,
                       task.trial})) {
        tasks.push_back(task);
      }
    }
    outcome.already_done = outcome.total - static_cast<int>(tasks.size());
    if (!has_manifest) {
      nlohmann::json manifest = ManifestJson(spec, problems, control.plugins);
      if (control.shard) {
        manifest["shard"] = {{"index", control.shard->index}, {"count", control.shard->count}};
      }
      writer->WriteManifest(manifest);
    }
    writer->OpenTrials(valid_bytes);  // drops a line a killed run left cut short
  } catch (...) {
    error = std::current_exception();
  }
  mpi::Agree(error);

  if (control.progress && !tasks.empty()) WarnOfCutSchedules(spec, problems, registries, control.progress);
  ProgressDisplay progress(outcome.total, outcome.already_done, control.progress, !control.quiet);
  const auto sink = [&](TrialRecord record) {
    writer->Append(record);
    ++outcome.finished;
    if (record.result.termination == Termination::kFailed) ++outcome.failed;
    progress.Advance();
  };
  if (!distributed) {
    IsolationStats stats;
    outcome.stopped =
        RunTasks(spec, problems, registries, tasks, control.stop, sink, control.isolation, &stats);
    outcome.isolated = stats.isolated;
    outcome.worker_starts = stats.worker_starts;
    if (!stats.overhead_seconds.empty()) {
      std::vector<double> x = stats.overhead_seconds;
      std::sort(x.begin(), x.end());
      outcome.isolation_overhead_median_ms = 1e3 * x[x.size() / 2];
      double sum = 0;
      for (const double v : x) sum += v;
      outcome.isolation_overhead_mean_ms = 1e3 * sum / static_cast<double>(x.size());
    }
  } else {
    std::vector<mpi::WireTask> wire;
    for (const std::size_t i : LongestFirst(spec, problems, tasks)) {
      wire.push_back({static_cast<std::int64_t>(tasks[i].problem),
                      static_cast<std::int64_t>(tasks[i].algorithm), tasks[i].trial});
    }
    mpi::ScheduleStats stats;
    outcome.stopped = mpi::Schedule(
        wire, control.stop,
        [&](const mpi::WireTask&, const mpi::TaskReply& reply) {
          sink(TrialRecordFromJson(ParseJson(reply.payload, "a worker's record")));
        },
        [&](int busy, int workers) {
          progress.SetNote(fmt::format("{}/{} ranks busy", busy, workers));
        },
        &stats);
    outcome.mpi_workers = stats.workers;
    outcome.worker_stop_code = stats.worker_stop_code;
    const auto median_ms = [](std::vector<double> x) {
      if (x.empty()) return 0.0;
      std::sort(x.begin(), x.end());
      return 1e3 * x[x.size() / 2];
    };
    outcome.mpi_overhead_median_ms = median_ms(stats.overhead_seconds);
    outcome.mpi_serialise_median_ms = median_ms(stats.serialise_seconds);
    outcome.mpi_handle_median_ms = median_ms(stats.handle_seconds);
    double sum = 0;
    for (const double x : stats.overhead_seconds) sum += x;
    outcome.mpi_overhead_mean_ms =
        stats.overhead_seconds.empty()
            ? 0.0
            : 1e3 * sum / static_cast<double>(stats.overhead_seconds.size());
  }
  progress.Finish();
  return outcome;
}

std::vector<TrialRecord> RunExperiment(ExperimentSpec spec, const Registries& registries) {
  const auto problems = PrepareRun(spec, registries);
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

std::vector<TrialRecord> RunTrials(ExperimentSpec spec, const Registries& registries,
                                   const std::vector<TrialKey>& keys) {
  const auto problems = PrepareRun(spec, registries);
  std::vector<Task> tasks;
  for (const TrialKey& key : keys) {
    // Named references, not a structured binding: clang 14 (the fuzz build) cannot capture one.
    const std::string& problem = std::get<0>(key);
    const std::string& algorithm = std::get<1>(key);
    const int trial = std::get<2>(key);
    const auto p = std::find_if(spec.problems.begin(), spec.problems.end(),
                                [&](const ProblemSpec& s) { return s.label == problem; });
    const auto a = std::find_if(spec.algorithms.begin(), spec.algorithms.end(),
                                [&](const AlgorithmSpec& s) { return s.label == algorithm; });
    if (p == spec.problems.end() || a == spec.algorithms.end() || trial < 0 ||
        trial >= spec.trials) {
      throw InputError(
          fmt::format("trial ({}, {}, {}) is not in the spec", problem, algorithm, trial));
    }
    tasks.push_back({static_cast<std::size_t>(p - spec.problems.begin()),
                     static_cast<std::size_t>(a - spec.algorithms.begin()), trial});
  }
  std::map<TrialKey, TrialRecord> done;
  RunTasks(spec, problems, registries, tasks, nullptr, [&](TrialRecord record) {
    TrialKey key{record.problem, record.algorithm, record.trial};
    done.emplace(std::move(key), std::move(record));
  });
  std::vector<TrialRecord> records;
  for (const auto& key : keys) records.push_back(done.at(key));
  return records;
}

}  // namespace trajbench
