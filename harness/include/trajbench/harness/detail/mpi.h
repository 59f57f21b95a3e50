#pragma once

// The MPI path of `run` (docs/scale-out.md) behind a narrow interface. Only harness/src/mpi_runner.cc includes
// <mpi.h>; it is the library trajbench::mpi, which a program installs with EnableMpi()
// (trajbench/harness/mpi.h), so that trajbench::harness and trajbench::cli need no MPI. These
// functions (harness/src/mpi.cc) dispatch to the installed Backend; without one nothing is
// ever launched. The runner (runner.cc) and `run` (cli/src/run.cc) are the only callers.

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace trajbench::mpi {

// Whether this program has MPI (a Backend is installed).
bool Built();

// Initialises MPI when the program has it and the environment says an MPI launcher started
// this process (mpirun sets OMPI_COMM_WORLD_SIZE, srun and others PMI_SIZE / PMIX_RANK);
// otherwise does nothing, so a plain `trajbench run` never touches MPI. Finalizes when
// destroyed. Every rank must hold one for as long as it runs. A program without MPI that a
// launcher started as one of several ranks throws InputError: each rank would run every trial
// into the same folder.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

// A launch with more than one rank is under way (a Session initialised MPI and size > 1).
bool Active();
int Rank();  // 0 when not active
int Size();  // 1 when not active

// What a worker throws when a collective check failed somewhere: rank 0 reports the error, the
// workers end quietly with `code` (HPC habit: one message, not one per rank).
class WorkerExit : public std::exception {
 public:
  explicit WorkerExit(int code) : code_(code) {}
  int code() const { return code_; }
  const char* what() const noexcept override { return "another rank reported the error"; }

 private:
  int code_;
};

// Collective: every rank passes its error of the phase just done (null for none). Returns when
// no rank has one. Otherwise the lowest failing rank's error ends every rank: rank 0 rethrows
// it (its own, or a copy of the same kind prefixed "rank K: "), the others throw WorkerExit.
void Agree(std::exception_ptr local);

// Collective: rank 0's `text` on every rank.
std::string Broadcast(const std::string& text);

// One trial to run, as indices into the spec's problems and algorithms.
struct WireTask {
  std::int64_t problem = 0, algorithm = 0, trial = 0;
};

// What a worker sends back for a task.
struct TaskReply {
  enum Status : std::int32_t {
    kDone = 0,
    kStopped = 1,
    kInputError = 2,
    kIoError = 3,
    kFailed = 70
  };
  Status status = kDone;
  std::string payload;             // the record as one JSON line (kDone) or the error's message
  double trial_seconds = 0.0;      // the trial's own time on the worker, outside the messages
  double serialise_seconds = 0.0;  // the worker's time to turn the record into its JSON line
};

// Per trial, overhead = the wall time from rank 0 sending the task to receiving the record,
// minus the trial's own time on the worker: the messages, serialising the record, and the
// wait for rank 0 and the worker to be scheduled (which a loaded machine lengthens).
struct ScheduleStats {
  int workers = 0;
  std::vector<double> overhead_seconds;   // one per trial sent back, in arrival order
  std::vector<double> serialise_seconds;  // of those, the worker's serialising
  std::vector<double> handle_seconds;     // rank 0's on_reply (parse and write the record)
  // The exit code a worker's own interrupt asked for (the payload of its kStopped reply), or 0
  // when no worker was interrupted: rank 0 exits with it when it had no signal of its own.
  int worker_stop_code = 0;
};

// Rank 0: hands `tasks` out in order, one at a time, to whichever worker asks next (a worker
// asks when it starts and with each reply), until all are done, `stop` is set, a worker
// stopped, or a reply is an error; then tells every worker to end and waits for each. On a
// stop it tells the busy workers at once, so that every rank stops its trial promptly. Calls
// `on_reply` (on rank 0, serialised) with each finished task and `on_busy` with the number
// of workers running a task after each change. An error from a worker or from `on_reply` is
// rethrown once every worker has ended. Returns whether the run stopped early.
bool Schedule(const std::vector<WireTask>& tasks, const std::atomic<bool>* stop,
              const std::function<void(const WireTask&, const TaskReply&)>& on_reply,
              const std::function<void(int busy, int workers)>& on_busy, ScheduleStats* stats);

// A worker: asks rank 0 for tasks and runs each with `run` (which catches its own errors
// into the reply), until rank 0 says to end. While a task runs, `trial_stop` is set when
// rank 0 says to stop or when `signal` (this process's interrupt flag) is set: the flag for
// the trial to watch.
void Serve(const std::function<TaskReply(const WireTask&)>& run, std::atomic<bool>* trial_stop,
           const std::atomic<bool>* signal);

// What trajbench::mpi provides (harness/src/mpi_runner.cc). `start` initialises MPI when a
// launcher started the process and returns whether it did (then `finish` finalizes it);
// the others are called only while started with more than one rank, and do what the
// functions above of the same name say.
struct Backend {
  bool (*start)();
  void (*finish)();
  int (*rank)();
  int (*size)();
  void (*agree)(std::exception_ptr local);
  std::string (*broadcast)(const std::string& text);
  bool (*schedule)(const std::vector<WireTask>& tasks, const std::atomic<bool>* stop,
                   const std::function<void(const WireTask&, const TaskReply&)>& on_reply,
                   const std::function<void(int busy, int workers)>& on_busy, ScheduleStats* stats);
  void (*serve)(const std::function<TaskReply(const WireTask&)>& run,
                std::atomic<bool>* trial_stop, const std::atomic<bool>* signal);
};
// Installs `backend` (static storage) for the Sessions to come.
void SetBackend(const Backend* backend);

}  // namespace trajbench::mpi
