#pragma once

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "trajbench/core/algorithm.h"
#include "trajbench/harness/registries.h"
#include "trajbench/harness/shard.h"
#include "trajbench/harness/spec.h"
#include "trajbench/results/trial_record.h"

namespace trajbench {

// A shared library that added entries to the registries (`trajbench --plugin`): the manifest
// lists each one, so that a result folder says what ran it.
struct PluginRecord {
  std::string name;    // the name the plugin gives itself
  std::string path;    // absolute, as loaded
  std::string sha256;  // of the file, as `sha256sum` prints it
};

// Which trials run in a child process of their own (docs/contained-trials.md).
enum class Isolation {
  kAuto,    // the trials of plugin algorithms and problems and of `external`
  kAlways,  // every trial
  kNever,   // none: every trial runs in this process
};
std::string_view ToString(Isolation isolation);
// Throws InputError naming the text and the valid values.
Isolation IsolationFromString(std::string_view text);

// How isolated trials run. A crash, abort, exception of any kind, exit() or time-out in an
// isolated trial becomes that trial's failed record, with the reason, and the run goes on; its
// results are bit-identical to the same trial run in-process.
struct IsolationControl {
  Isolation mode = Isolation::kNever;
  // The wall-clock limit of one isolated trial, in seconds (from the moment its problem is
  // ready in the worker); 0: none.
  double trial_timeout = 0.0;
  // The wall-clock limit of a worker's start (loading the plugins, building every problem of
  // the spec) and of a trial's problem being made ready in it, in seconds: a plugin whose
  // start-up hangs ends the run with a message naming it instead of hanging it.
  double startup_timeout = 300.0;
  // The program and arguments that serve trials over file descriptor 3 (ServeTrialWorker),
  // argv[0] an absolute path: `trajbench --plugin P... trial-worker`. Needed unless kNever.
  std::vector<std::string> worker_command;
  // The environment of the workers ("NAME=value"); the runner's own when empty.
  std::vector<std::string> worker_environment;
  // The registry names whose trials kAuto isolates (what the plugins added, and `external`).
  std::set<std::string> contained_algorithms;
  std::set<std::string> contained_problems;
};

struct RunControl {
  bool resume = false;  // finish the trials missing from the folder
  bool quiet = false;   // no progress display
  std::FILE* progress = stderr;
  const std::atomic<bool>* stop = nullptr;  // set it (Ctrl-C) to stop at the next evaluation
  // The exit code that `stop` being set means (128 + the signal): an MPI worker stopped by
  // its own signal sends it to rank 0 (RunOutcome::worker_stop_code).
  std::function<int()> stop_exit_code;
  // Run only the trials of these algorithm labels (empty: all). The folder still holds the
  // whole spec, so a later run without the filter, with `resume`, completes it.
  std::vector<std::string> only_algorithms;
  // Run only this shard's trials (harness/shard.h) and record it in the manifest; a resumed
  // folder must have been written for the same shard.
  std::optional<Shard> shard;
  // Written into a new folder's manifest as "plugins" (absent when empty); a resume with other
  // plugins than the folder's is noted on `progress`.
  std::vector<PluginRecord> plugins;
  IsolationControl isolation;
};

struct RunOutcome {
  int total = 0;         // trials in the spec (of the chosen algorithms)
  int already_done = 0;  // found finished in the folder
  int finished = 0;      // run and written now
  int failed = 0;        // of those, ended with an error (recorded, the run went on)
  bool stopped = false;  // the stop flag ended the run early; the missing trials can resume
  // Under mpirun, on rank 0: the exit code of a worker stopped by its own signal (0: none).
  int worker_stop_code = 0;
  // Under mpirun with more than one rank: false on the workers (rank 0 alone reports), and on
  // rank 0 the workers' count and the MPI overhead per trial (mpi::ScheduleStats), its median
  // and mean in ms.
  bool reporter = true;
  int mpi_workers = 0;
  double mpi_overhead_median_ms = 0.0, mpi_overhead_mean_ms = 0.0;
  double mpi_serialise_median_ms = 0.0;  // of the overhead, the worker's serialising
  double mpi_handle_median_ms = 0.0;     // rank 0's parsing and writing of a record
  // Isolated trials: how many ran in worker processes, how many workers were started (one per
  // trial slot, and one more after each that died), and the cost per trial beyond the trial
  // itself (the request, the record's serialising and parsing, the round trip), in ms.
  int isolated = 0;
  int worker_starts = 0;
  double isolation_overhead_median_ms = 0.0, isolation_overhead_mean_ms = 0.0;
};

// Runs `spec` into the result folder `dir`: manifest.json first, then one line of trials.jsonl
// per finished trial, appended and flushed as it ends (results/FORMAT.md). A folder that
// already holds results is refused unless `control.resume`, which runs only the missing trials
// and refuses a folder whose spec hash differs. Throws InputError before any trial for a bad
// spec or folder.
//
// Under mpirun with more than one rank (an mpi::Session initialised MPI), every rank calls it
// with the same spec: rank 0 checks the folder, hands trials out one at a time to the workers
// as they ask, longest expected first, and alone writes; each worker builds the problems once
// and runs its trials with spec.threads threads. Errors are agreed on by all ranks (detail/mpi.h).
RunOutcome RunExperimentToFolder(ExperimentSpec spec, const Registries& registries,
                                 const std::filesystem::path& dir, const RunControl& control = {});

// The worker side of isolated trials: reads the resolved spec and then trial requests on the
// stream socket `fd`, runs each trial in this process with `registries` (building and keeping
// each problem on first use) and writes its record back, until the socket closes. Returns the
// process exit code (0 at the end of the requests, 70 on a broken channel).
int ServeTrialWorker(const Registries& registries, int fd);

// The same in memory, records sorted by (problem, algorithm, trial) in the spec's order.
std::vector<TrialRecord> RunExperiment(ExperimentSpec spec, const Registries& registries);

// The trials `keys` (problem label, algorithm label, trial) of `spec` in memory, on
// spec.threads cores, in the order of `keys`; InputError for a key not in the spec.
std::vector<TrialRecord> RunTrials(ExperimentSpec spec, const Registries& registries,
                                   const std::vector<TrialKey>& keys);

// The algorithm of `spec` as it runs on the problem labelled `problem`: its options there,
// wrapped in staged refinement when the spec asks for it.
std::unique_ptr<Algorithm> CreateAlgorithm(const Registries& registries, const AlgorithmSpec& spec,
                                           const std::string& problem);

}  // namespace trajbench
