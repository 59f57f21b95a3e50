#pragma once

// What a process that trajbench starts and talks to in lines needs, shared by the `external`
// algorithm's client (algorithms/src/external.cc) and the isolated trials' worker
// (harness/src/trial_process.cc): a child in a process group of its own that dies with the
// thread that started it, its reaping and killing, and a line read from a descriptor with a
// deadline and a stop flag.

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace trajbench::detail {

// A child process in a process group of its own (one kill ends it with all it started in that
// group), killed by the kernel if the thread that started it ends first.
class ChildGroup {
 public:
  ChildGroup() = default;
  ChildGroup(const ChildGroup&) = delete;
  ChildGroup& operator=(const ChildGroup&) = delete;

  // Forks. The child joins its own group, asks for SIGKILL at its parent thread's death, and
  // runs `exec_in_child`, which may make async-signal-safe calls only (the parent may have
  // threads) and must end in an exec or _exit. Returns false when fork failed (errno says why).
  bool Start(const std::function<void()>& exec_in_child);

  pid_t pid() const { return pid_; }
  bool started() const { return pid_ > 0; }
  bool reaped() const { return reaped_; }
  int status() const { return status_; }  // the wait status, once reaped

  // Reaps the child if it has ended; whether it is reaped.
  bool TryReap();
  // Waits up to `grace` for the child to end; whether it is reaped.
  bool WaitReaped(std::chrono::milliseconds grace);
  // Kills what is left of the group (SIGKILL) and reaps the child; afterwards nothing is
  // started.
  void KillAndReap();

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
};

// How a wait status reads in a message: "was killed by signal 11 (SIGSEGV: Segmentation
// fault)", "exited with status 0".
std::string DescribeWaitStatus(int status);

// Reads a descriptor a line at a time: the bytes read past a line's end are kept for the next.
class LineReader {
 public:
  enum class Status { kLine, kClosed, kTimedOut, kStopped, kTooLong };

  explicit LineReader(std::size_t max_line_bytes = std::size_t{256} << 20)
      : max_line_bytes_(max_line_bytes) {}

  // Reads one line (without its newline) from `fd` into `line`. Waits until `deadline` (none:
  // for ever); kStopped as soon as `stopped` (when given) says so, asked every `stop_poll`;
  // kClosed at the end of the stream or a reset connection; kTooLong when more than the limit
  // has come without a newline. Throws std::system_error when poll or read fail otherwise.
  Status Read(int fd, std::string& line,
              std::optional<std::chrono::steady_clock::time_point> deadline,
              const std::function<bool()>& stopped, std::chrono::milliseconds stop_poll);

  // Whether bytes of an unfinished line are waiting.
  bool holds_partial_line() const { return !buffer_.empty(); }
  void Clear() {
    buffer_.clear();
    scanned_ = 0;
  }

 private:
  std::size_t max_line_bytes_;
  std::string buffer_;
  std::size_t scanned_ = 0;  // bytes of buffer_ already searched for a newline
};

}  // namespace trajbench::detail
