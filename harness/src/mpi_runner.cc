// The MPI path of `run`: the one file that includes <mpi.h> (harness/detail/mpi.h has the
// contract), the library trajbench::mpi; EnableMpi() installs it.
//
// Protocol, on MPI_COMM_WORLD: a worker sends a Reply (tag kReplyTag: a ReplyHeader, then the
// payload's bytes) to rank 0, first with task.problem = -1 (ready), then one per task; rank 0
// answers each with a WireTask (tag kTaskTag), problem = -1 meaning "end". On a stop, rank 0
// sends each busy worker an empty message (tag kStopTag), which a thread of the worker's
// watches for while the trial runs (MPI_THREAD_SERIALIZED: it alone calls MPI meanwhile).
// Rank 0 alone touches the result folder.

#include <fmt/format.h>
#include <mpi.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "trajbench/core/error.h"
#include "trajbench/harness/detail/mpi.h"
#include "trajbench/harness/mpi.h"

namespace trajbench::mpi {
namespace {

constexpr int kReplyTag = 1;
constexpr int kTaskTag = 2;
constexpr int kErrorTag = 3;
constexpr int kStopTag = 4;

bool g_initialised = false;  // by a Session: Finalize is ours to call
bool g_serialized = false;   // MPI_THREAD_SERIALIZED provided: a worker may watch for a stop
int g_rank = 0;
int g_size = 1;

bool Launched() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

struct ReplyHeader {
  WireTask task;
  std::int32_t status = 0;
  double trial_seconds = 0.0;
  double serialise_seconds = 0.0;
};

void Check(int code, const char* what) {
  if (code != MPI_SUCCESS)
    throw std::runtime_error(fmt::format("{} failed (MPI error {})", what, code));
}

void SendReply(const WireTask& task, const TaskReply& reply) {
  ReplyHeader header{task, static_cast<std::int32_t>(reply.status), reply.trial_seconds,
                     reply.serialise_seconds};
  std::string buffer(sizeof header + reply.payload.size(), '\0');
  std::memcpy(buffer.data(), &header, sizeof header);
  std::memcpy(buffer.data() + sizeof header, reply.payload.data(), reply.payload.size());
  Check(MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, 0, kReplyTag,
                 MPI_COMM_WORLD),
        "MPI_Send");
}

void SendTask(int worker, const WireTask& task) {
  Check(MPI_Send(&task, 3, MPI_INT64_T, worker, kTaskTag, MPI_COMM_WORLD), "MPI_Send");
}

// An exception of the kind `status` names, for rank 0 to rethrow a worker's error.
std::exception_ptr ErrorOf(int status, const std::string& message) {
  switch (status) {
    case TaskReply::kInputError:
      return std::make_exception_ptr(InputError(message));
    case TaskReply::kIoError:
      return std::make_exception_ptr(IoError(message));
    default:
      return std::make_exception_ptr(std::runtime_error(message));
  }
}

bool Start() {
  int already = 0;
  MPI_Initialized(&already);
  if (already || !Launched()) return false;
  int provided = MPI_THREAD_SINGLE;
  Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  g_initialised = true;
  g_serialized = provided >= MPI_THREAD_SERIALIZED;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  return true;
}

void Finish() {
  if (!g_initialised) return;
  g_initialised = false;
  MPI_Finalize();
}

int Rank() { return g_rank; }
int Size() { return g_size; }

void Agree(std::exception_ptr local) {
  int status = TaskReply::kDone;
  std::string message;
  if (local) {
    try {
      std::rethrow_exception(local);
    } catch (const InputError& e) {
      status = TaskReply::kInputError, message = e.what();
    } catch (const IoError& e) {
      status = TaskReply::kIoError, message = e.what();
    } catch (const std::exception& e) {
      status = TaskReply::kFailed, message = e.what();
    } catch (...) {
      status = TaskReply::kFailed, message = "unknown error";
    }
  }
  const int mine = local ? g_rank : g_size;
  int first = g_size;
  Check(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
  if (first == g_size) return;
  int code = status;  // the failing rank's kind of error, so every rank exits with one code
  Check(MPI_Bcast(&code, 1, MPI_INT, first, MPI_COMM_WORLD), "MPI_Bcast");
  if (g_rank == 0) {
    if (first == 0) std::rethrow_exception(local);
    MPI_Status probe;
    Check(MPI_Probe(first, kErrorTag, MPI_COMM_WORLD, &probe), "MPI_Probe");
    int size = 0;
    MPI_Get_count(&probe, MPI_BYTE, &size);
    std::string text(static_cast<std::size_t>(size), '\0');
    Check(
        MPI_Recv(text.data(), size, MPI_BYTE, first, kErrorTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
    const int kind = text.empty() ? static_cast<int>(TaskReply::kFailed) : text[0];
    std::rethrow_exception(ErrorOf(kind, fmt::format("rank {}: {}", first, text.substr(1))));
  }
  if (first == g_rank) {
    const std::string text = std::string(1, static_cast<char>(status)) + message;
    Check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_BYTE, 0, kErrorTag,
                   MPI_COMM_WORLD),
          "MPI_Send");
  }
  throw WorkerExit(code);
}

std::string Broadcast(const std::string& text) {
  std::int64_t size = static_cast<std::int64_t>(text.size());
  Check(MPI_Bcast(&size, 1, MPI_INT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string result = g_rank == 0 ? text : std::string(static_cast<std::size_t>(size), '\0');
  Check(MPI_Bcast(result.data(), static_cast<int>(size), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return result;
}

bool Schedule(const std::vector<WireTask>& tasks, const std::atomic<bool>* stop,
              const std::function<void(const WireTask&, const TaskReply&)>& on_reply,
              const std::function<void(int busy, int workers)>& on_busy, ScheduleStats* stats) {
  using Clock = std::chrono::steady_clock;
  prctl(PR_SET_TIMERSLACK, 1000UL);  // ns: the default 50 us would stretch each poll's sleep
  const int workers = g_size - 1;
  std::vector<Clock::time_point> sent_at(static_cast<std::size_t>(g_size));
  std::vector<char> running_task(static_cast<std::size_t>(g_size), 0);
  bool stop_sent = false;
  std::size_t next = 0;
  int running = workers;  // workers not yet told to end
  int busy = 0;
  bool stopped = false;
  std::exception_ptr error;
  ScheduleStats local;
  local.workers = workers;
  std::string buffer;
  while (running > 0) {
    // Poll rather than block: a blocking receive spins a core in OpenMPI, and rank 0 shares
    // the machine with workers. 20 us of sleep (with the timer slack cut to 1 us in Schedule)
    // bounds the latency it adds per trial.
    int ready = 0;
    MPI_Status probe;
    Check(MPI_Iprobe(MPI_ANY_SOURCE, kReplyTag, MPI_COMM_WORLD, &ready, &probe), "MPI_Iprobe");
    if (!stop_sent && ((stop && stop->load()) || stopped)) {
      // One empty message to each worker still running a trial: it stops that trial now
      // rather than when it would have ended. Its reply is then a kStopped one.
      stop_sent = true;
      stopped = true;
      for (int w = 1; w < g_size; ++w) {
        if (running_task[static_cast<std::size_t>(w)]) {
          Check(MPI_Send(nullptr, 0, MPI_BYTE, w, kStopTag, MPI_COMM_WORLD), "MPI_Send");
        }
      }
    }
    if (!ready) {
      const timespec pause{0, 20000};
      nanosleep(&pause, nullptr);
      continue;
    }
    int size = 0;
    MPI_Get_count(&probe, MPI_BYTE, &size);
    buffer.resize(static_cast<std::size_t>(size));
    const int worker = probe.MPI_SOURCE;
    Check(MPI_Recv(buffer.data(), size, MPI_BYTE, worker, kReplyTag, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
    const auto received = Clock::now();
    if (buffer.size() < sizeof(ReplyHeader)) {
      if (!error) error = ErrorOf(TaskReply::kFailed, fmt::format("rank {}: short reply", worker));
    } else {
      ReplyHeader header;
      std::memcpy(&header, buffer.data(), sizeof header);
      if (header.task.problem >= 0) {  // a reply, not the first request
        --busy;
        running_task[static_cast<std::size_t>(worker)] = 0;
        TaskReply reply{static_cast<TaskReply::Status>(header.status), buffer.substr(sizeof header),
                        header.trial_seconds, header.serialise_seconds};
        if (reply.status == TaskReply::kDone) {
          const double round_trip =
              std::chrono::duration<double>(received - sent_at[static_cast<std::size_t>(worker)])
                  .count();
          local.overhead_seconds.push_back(std::max(0.0, round_trip - reply.trial_seconds));
          local.serialise_seconds.push_back(reply.serialise_seconds);
          if (!error) {
            try {
              on_reply(header.task, reply);
            } catch (...) {
              error = std::current_exception();
            }
          }
          local.handle_seconds.push_back(
              std::chrono::duration<double>(Clock::now() - received).count());
        } else if (reply.status == TaskReply::kStopped) {
          stopped = true;
          if (local.worker_stop_code == 0 && !reply.payload.empty()) {
            local.worker_stop_code = std::atoi(reply.payload.c_str());
          }
        } else if (!error) {
          error = ErrorOf(reply.status, fmt::format("rank {}: {}", worker, reply.payload));
        }
      }
    }
    if (stop && stop->load()) stopped = true;
    if (!error && !stopped && next < tasks.size()) {
      sent_at[static_cast<std::size_t>(worker)] = Clock::now();
      SendTask(worker, tasks[next++]);
      running_task[static_cast<std::size_t>(worker)] = 1;
      ++busy;
    } else {
      SendTask(worker, WireTask{-1, -1, -1});
      --running;
    }
    on_busy(busy, workers);
  }
  if (stats) *stats = std::move(local);
  if (error) std::rethrow_exception(error);
  return stopped || next < tasks.size();
}

// Receives rank 0's stop message if one has arrived; returns whether one had.
bool TakeStopMessage() {
  int arrived = 0;
  Check(MPI_Iprobe(0, kStopTag, MPI_COMM_WORLD, &arrived, MPI_STATUS_IGNORE), "MPI_Iprobe");
  if (arrived) {
    Check(MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStopTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv");
  }
  return arrived != 0;
}

// Runs `run(task)` while a second thread watches for rank 0's stop message and for `signal`,
// and sets `trial_stop` on either. The thread alone calls MPI until it is joined.
TaskReply RunWatched(const std::function<TaskReply(const WireTask&)>& run, const WireTask& task,
                     std::atomic<bool>* trial_stop, const std::atomic<bool>* signal) {
  std::mutex mutex;
  std::condition_variable wake;
  bool done = false;
  std::thread watcher([&] {
    std::unique_lock lock(mutex);
    while (!done) {
      if (signal && signal->load()) trial_stop->store(true);
      if (g_serialized && !trial_stop->load() && TakeStopMessage()) trial_stop->store(true);
      // 1 ms between looks: a stop's latency, at no cost to the trial; the trial's end wakes
      // the thread at once.
      wake.wait_for(lock, std::chrono::milliseconds(1), [&] { return done; });
    }
  });
  const auto finish = [&] {
    {
      std::lock_guard lock(mutex);
      done = true;
    }
    wake.notify_one();
    watcher.join();
  };
  TaskReply reply;
  try {
    reply = run(task);
  } catch (...) {
    finish();
    throw;
  }
  finish();
  return reply;
}

void Serve(const std::function<TaskReply(const WireTask&)>& run, std::atomic<bool>* trial_stop,
           const std::atomic<bool>* signal) {
  prctl(PR_SET_TIMERSLACK, 1000UL);
  WireTask task{-1, -1, -1};
  SendReply(task, TaskReply{});  // ready
  for (;;) {
    // As on rank 0, a polled receive: a blocking one would spin this core while the worker
    // waits, and starve the other ranks of an oversubscribed machine.
    MPI_Request request;
    Check(MPI_Irecv(&task, 3, MPI_INT64_T, 0, kTaskTag, MPI_COMM_WORLD, &request), "MPI_Irecv");
    for (int done = 0;;) {
      Check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
      if (done) break;
      const timespec pause{0, 20000};
      nanosleep(&pause, nullptr);
    }
    if (task.problem < 0) {
      // A stop message that crossed this worker's last reply: received, so none is left
      // pending at MPI_Finalize.
      while (TakeStopMessage()) {
      }
      return;
    }
    SendReply(task, RunWatched(run, task, trial_stop, signal));
  }
}

constexpr Backend kMpiBackend{Start, Finish, Rank, Size, Agree, Broadcast, Schedule, Serve};

}  // namespace
}  // namespace trajbench::mpi

namespace trajbench {

void EnableMpi() { mpi::SetBackend(&mpi::kMpiBackend); }

}  // namespace trajbench
