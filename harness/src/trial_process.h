#pragma once

// The process side of contained trials (docs/contained-trials.md): a worker program started by
// fork and exec in a process group of its own, and the line channel over which the runner
// hands it trials and reads their records back.

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "trajbench/core/detail/child_process.h"

namespace trajbench::detail {

// One end of a stream socket, read and written a line at a time. Writes never raise SIGPIPE
// (a worker that died is a closed channel, not a signal that kills the runner).
class LineChannel {
 public:
  // A record line is as long as its trace: no limit.
  explicit LineChannel(int fd = -1) : fd_(fd), reader_(std::numeric_limits<std::size_t>::max()) {}
  ~LineChannel() { Close(); }
  LineChannel(const LineChannel&) = delete;
  LineChannel& operator=(const LineChannel&) = delete;

  int fd() const { return fd_; }
  void Close();
  void Reset(int fd) {
    Close();
    fd_ = fd;
    reader_.Clear();
  }

  // Writes `line` and a newline; false when the other end is gone.
  bool Send(const std::string& line);

  enum class Status { kLine, kClosed, kTimedOut, kStopped };
  // Reads one line (without its newline) into `line`. Waits until `deadline` (none: for ever)
  // and returns kStopped as soon as `stop` is set, polling it every few milliseconds.
  Status Receive(std::string& line,
                 std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt,
                 const std::atomic<bool>* stop = nullptr);

 private:
  int fd_;
  LineReader reader_;
};

// A child process running `argv` (argv[0] an absolute path) with `environment`, the other end
// of a socket on its file descriptor 3, in a process group of its own (so that one kill ends
// it with anything it started in that group) and killed by the kernel if the thread that
// started it ends first. The destructor kills the group and reaps the child: nothing is left
// behind.
class WorkerProcess {
 public:
  WorkerProcess(const std::vector<std::string>& argv, const std::vector<std::string>& environment);
  ~WorkerProcess() { Kill(); }
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  LineChannel& channel() { return channel_; }
  pid_t pid() const { return child_.pid(); }

  // Kills the process group (SIGKILL) and reaps the child.
  void Kill();
  // After the channel closed: waits up to `grace` for the child to end (killing its group
  // then), reaps it and says how it ended: "was killed by signal 11 (SIGSEGV: Segmentation
  // fault)", "exited with status 0".
  std::string Reap(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));

 private:
  ChildGroup child_;
  LineChannel channel_;
};

}  // namespace trajbench::detail
