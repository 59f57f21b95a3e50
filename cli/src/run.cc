#include <fmt/format.h>
#include <fmt/std.h>

#include <cstdlib>

#include "commands.h"
#include "flags.h"
#include "interrupt.h"
#include "trajbench/core/error.h"
#include "trajbench/harness/detail/mpi.h"
#include "trajbench/harness/runner.h"
#include "trajbench/harness/shard.h"
#include "trajbench/harness/suite.h"
#include "trajbench/results/report.h"

namespace trajbench::cli {
namespace {

// The flags that build or override a spec.
struct SpecFlags {
  std::string spec_file;
  std::string suite, scale = "quick";
  std::vector<std::string> problems, algorithms;
  std::optional<int> trials, threads;
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> budget;

  void AddTo(CLI::App* command) {
    command->add_option("spec", spec_file, "experiment spec (JSON); optional with -p and -a")
        ->check(CLI::ExistingFile);
    command->add_option("--suite", suite,
                        "a benchmark suite, by name (trajbench list suites) or file; -a then "
                        "picks its algorithms by label or adds any other");
    command->add_option("--scale", scale, "the suite's scale: quick or full")
        ->capture_default_str();
    command->add_option("--problems,-p", problems, "problems, as name or name:key=value,...");
    command->add_option("--algorithms,-a", algorithms,
                        "algorithms, as name, name:key=value,... or label=name:key=value,... "
                        "(with --suite also the suite's labels)");
    AddIntegerFlag<int>(command, "--trials", trials, "trials per problem and algorithm", 1);
    AddIntegerFlag<std::uint64_t>(command, "--seed", seed, "master seed", 0);
    AddIntegerFlag<std::int64_t>(command, "--budget", budget, "evaluations per trial", 1);
    AddIntegerFlag<int>(command, "--threads", threads,
                        fmt::format("cores to use, at most {}", kMaxThreads), 1, kMaxThreads);
  }

  ExperimentSpec Build(const Registries& registries) const {
    ExperimentSpec spec;
    if (!suite.empty()) return BuildSuite(registries);
    if (!spec_file.empty() && IsSuiteFile(spec_file)) {  // a suite file given as the spec
      SpecFlags as_suite = *this;
      as_suite.suite = spec_file;
      as_suite.spec_file.clear();
      return as_suite.BuildSuite(registries);
    }
    if (!spec_file.empty()) spec = LoadSpec(spec_file);
    if (!problems.empty()) {
      spec.problems.clear();
      for (const auto& p : problems) spec.problems.push_back(ParseProblemArgument(p));
    }
    if (!algorithms.empty()) {
      spec.algorithms.clear();
      for (const auto& a : algorithms) spec.algorithms.push_back(ParseAlgorithmArgument(a));
    }
    if (trials) spec.trials = *trials;
    if (seed) spec.seed = *seed;
    if (budget) spec.budget = *budget;
    if (threads) spec.threads = *threads;
    if (spec.problems.empty() || spec.algorithms.empty()) {
      throw InputError("give a spec file, or both --problems and --algorithms");
    }
    return spec;
  }

  // --suite: the suite's spec at --scale; its instances are fixed, -a picks its algorithms by
  // label and adds any other (SelectAlgorithms).
  ExperimentSpec BuildSuite(const Registries& registries) const {
    if (!spec_file.empty()) throw InputError("--suite: give a suite or a spec file, not both");
    if (!problems.empty())
      throw InputError("--suite: a suite's instances are fixed; -p is not taken with it");
    const Suite loaded = LoadSuite(suite);
    ExperimentSpec spec = loaded.Spec(scale);
    if (!algorithms.empty()) {
      SelectAlgorithms(spec, algorithms, registries, loaded.added_restart.at(scale));
    }
    if (trials) spec.trials = *trials;
    if (seed) spec.seed = *seed;
    if (budget) spec.budget = *budget;
    if (threads) spec.threads = *threads;
    return spec;
  }
};

// --shard K/N, or auto from Slurm's array variables.
Shard ParseShardFlag(const std::string& text) {
  if (text != "auto") return ParseShard(text);
  return ShardFromSlurm([](const char* name) -> std::optional<std::string> {
    const char* value = std::getenv(name);
    return value ? std::optional<std::string>(value) : std::nullopt;
  });
}

}  // namespace

Command AddTrialWorkerCommand(CLI::App& app, const Registries& registries) {
  auto* command = app.add_subcommand("trial-worker", "serves isolated trials to a run (internal)");
  command->group("");  // not in --help: started by `run` only
  return {command, [&registries] { return ServeTrialWorker(registries, 3); }};
}

Command AddRunCommand(CLI::App& app, const Registries& registries,
                      const std::vector<PluginRecord>& plugins, const IsolationControl& isolation) {
  auto* command = app.add_subcommand(
      "run", "run problems x algorithms x trials into a result folder, then print a summary");
  auto flags = std::make_shared<SpecFlags>();
  auto output = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto shard = std::make_shared<std::string>();
  auto isolate = std::make_shared<std::string>();
  auto trial_timeout = std::make_shared<double>(0.0);
  auto startup_timeout = std::make_shared<double>(IsolationControl{}.startup_timeout);
  flags->AddTo(command);
  command->add_option("-o,--output", *output, "result folder (created if missing)")->required();
  command->add_flag("--resume", *resume, "finish the trials missing from the result folder");
  command->add_flag("--quiet,-q", *quiet, "no progress display");
  command->add_option("--shard", *shard,
                      "run only shard K of N (K/N, 0 <= K < N; 'auto': from Slurm's "
                      "SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT); merge the folders after");
  command->add_option("--isolate", *isolate,
                      "run trials in worker processes, so that a crash, hang or exit() fails "
                      "only its trial: auto (plugins' and external's trials), always, never "
                      "(default: the spec's, else auto)");
  AddRealFlag(command, "--trial-timeout", *trial_timeout,
              "wall-clock limit of one isolated trial in seconds (0: none; default: the spec's)",
              0.0, false, 1e9);
  AddRealFlag(command, "--startup-timeout", *startup_timeout,
              "wall-clock limit in seconds of a trial worker's start (plugins loaded, problems "
              "built) and of a trial's problem being ready in it",
              0.0, true, 1e9);
  return {
      command, [=, &registries, &plugins] {
        // Under mpirun every rank runs this; rank 0 alone prints (the workers end quietly
        // with the code rank 0 reports).
        const mpi::Session session;
        ExperimentSpec spec;
        RunControl control{.resume = *resume,
                           .quiet = *quiet,
                           .stop = InstallInterruptHandler(),
                           .plugins = plugins};
        std::exception_ptr error;
        try {
          // The folder's path goes into JSON (reports, merges), which holds UTF-8 only.
          if (!IsValidUtf8(*output)) {
            throw InputError("-o: the result folder's path is not valid UTF-8; choose a path "
                             "of UTF-8 characters");
          }
          spec = flags->Build(registries);
          if (!shard->empty()) control.shard = ParseShardFlag(*shard);
          control.isolation = isolation;
          control.isolation.mode = IsolationFromString(
              !isolate->empty() ? *isolate : (spec.isolate.empty() ? "auto" : spec.isolate));
          control.isolation.trial_timeout =
              command->count("--trial-timeout") ? *trial_timeout : spec.trial_timeout;
          control.isolation.startup_timeout = *startup_timeout;
          if (control.isolation.mode == Isolation::kNever && control.isolation.trial_timeout > 0) {
            throw InputError(fmt::format(
                "--trial-timeout {}: a time limit needs isolated trials; it is refused with "
                "--isolate never",
                control.isolation.trial_timeout));
          }
        } catch (...) {
          error = std::current_exception();
        }
        if (mpi::Rank() != 0) {
          try {
            mpi::Agree(error);
            control.quiet = true;
            control.progress = nullptr;
            control.stop_exit_code = InterruptedExitCode;
            RunExperimentToFolder(spec, registries, *output, control);
            // A worker stopped by rank 0 (another rank's signal) ends with 0: rank 0 and the
            // signalled rank give the run's code.
            return control.stop->load() ? InterruptedExitCode() : 0;
          } catch (const mpi::WorkerExit& e) {
            return e.code();
          }
        }
        mpi::Agree(error);
        const RunOutcome outcome = RunExperimentToFolder(spec, registries, *output, control);
        if (outcome.mpi_workers > 0 && !*quiet) {
          fmt::print(stderr,
                     "mpi: {} ranks ({} workers); MPI overhead per trial (round trip beyond the "
                     "trial: messages and serialising): median {:.3f} ms, mean {:.3f} ms; "
                     "serialising {:.3f} ms; rank 0 parses and writes a record in {:.3f} ms\n",
                     outcome.mpi_workers + 1, outcome.mpi_workers, outcome.mpi_overhead_median_ms,
                     outcome.mpi_overhead_mean_ms, outcome.mpi_serialise_median_ms,
                     outcome.mpi_handle_median_ms);
        }
        if (outcome.worker_starts > 0 && !*quiet) {
          fmt::print(stderr,
                     "isolation: {} trials in worker processes ({} started); overhead per "
                     "trial: median {:.3f} ms, mean {:.3f} ms\n",
                     outcome.isolated, outcome.worker_starts,
                     outcome.isolation_overhead_median_ms, outcome.isolation_overhead_mean_ms);
        }
        if (outcome.stopped) {
          fmt::print(stderr, "{}: {} of {} trials are in {}; run again with --resume to finish\n",
                     InterruptedReason(), outcome.already_done + outcome.finished, outcome.total,
                     *output);
          // Under mpirun a worker's own signal may be what stopped the run: its code.
          return control.stop->load() || outcome.worker_stop_code == 0 ? InterruptedExitCode()
                                                                     : outcome.worker_stop_code;
        }
        if (outcome.total == 0) {
          // A shard with no trial of its own (more shards than trials): a valid, empty folder
          // that `merge` takes with the others.
          fmt::print("0 trials in {} ({} has none of the spec's trials)\n", *output,
                     control.shard ? fmt::format("shard {}/{}", control.shard->index,
                                                 control.shard->count)
                                   : std::string("this run"));
          return control.stop->load() ? InterruptedExitCode() : 0;
        }
        fmt::print("{}", FormatTerminalTable(BuildReport(LoadResultFolder(*output))));
        fmt::print("\n{} trials in {} ({} run now, {} already there{})\n", outcome.total, *output,
                   outcome.finished, outcome.already_done,
                   outcome.failed ? fmt::format(", {} failed", outcome.failed) : "");
        // An interrupt during the summary: every trial is in the folder, but the process was
        // asked to stop, and its exit code says so.
        if (control.stop->load()) {
          fmt::print(stderr, "{} during the summary; every trial is in {}\n",
                     InterruptedReason(), *output);
          return InterruptedExitCode();
        }
        return outcome.failed ? 1 : 0;
      }};
}

}  // namespace trajbench::cli
