#include "trajbench/core/detail/child_process.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>
#include <thread>

namespace trajbench::detail {

using Clock = std::chrono::steady_clock;

bool ChildGroup::Start(const std::function<void()>& exec_in_child) {
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) return false;
  if (pid_ == 0) {
    ::setpgid(0, 0);
    // Dies with the thread that started it (a runner killed by SIGKILL leaves no child behind);
    // the check closes the race with a parent that died before the request.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    exec_in_child();
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also from the parent: whichever runs first, the group exists
  reaped_ = false;
  return true;
}

bool ChildGroup::TryReap() {
  if (reaped_ || pid_ <= 0) return reaped_;
  if (::waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  return reaped_;
}

bool ChildGroup::WaitReaped(std::chrono::milliseconds grace) {
  const auto deadline = Clock::now() + grace;
  while (!TryReap() && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return reaped_;
}

void ChildGroup::KillAndReap() {
  if (pid_ <= 0) return;
  ::kill(-pid_, SIGKILL);  // what is left of the group: the child or its descendants
  if (!reaped_) {
    ::kill(pid_, SIGKILL);  // should the group not exist yet
    while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
  }
  pid_ = -1;
}

std::string DescribeWaitStatus(int status) {
  if (WIFSIGNALED(status)) {
    const char* name = sigabbrev_np(WTERMSIG(status));  // thread-safe, unlike strsignal
    const char* description = sigdescr_np(WTERMSIG(status));
    return fmt::format("was killed by signal {} (SIG{}: {})", WTERMSIG(status), name ? name : "?",
                       description ? description : "unknown");
  }
  if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
  return fmt::format("ended with wait status {}", status);
}

LineReader::Status LineReader::Read(int fd, std::string& line,
                                    std::optional<Clock::time_point> deadline,
                                    const std::function<bool()>& stopped,
                                    std::chrono::milliseconds stop_poll) {
  while (true) {
    const auto newline = buffer_.find('\n', scanned_);
    if (newline != std::string::npos) {
      line.assign(buffer_, 0, newline);
      buffer_.erase(0, newline + 1);
      scanned_ = 0;
      return Status::kLine;
    }
    scanned_ = buffer_.size();
    if (buffer_.size() > max_line_bytes_) return Status::kTooLong;
    if (stopped && stopped()) return Status::kStopped;
    long long wait_ms = stopped ? stop_poll.count() : -1;
    if (deadline) {
      const long long left =
          std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return Status::kTimedOut;
      wait_ms = wait_ms < 0 ? std::min<long long>(left + 1, 1 << 30)
                            : std::min<long long>(left + 1, wait_ms);
    }
    pollfd poll_fd{fd, POLLIN, 0};
    const int ready = ::poll(&poll_fd, 1, static_cast<int>(wait_ms));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw std::system_error(errno, std::generic_category(), "poll");
    if (ready == 0) continue;  // the deadline and the stop flag are asked above
    char chunk[65536];
    const ssize_t got = ::read(fd, chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got == 0 || (got < 0 && errno == ECONNRESET)) return Status::kClosed;
    if (got < 0) throw std::system_error(errno, std::generic_category(), "read");
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
}

}  // namespace trajbench::detail
