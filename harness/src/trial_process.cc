#include "trial_process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace trajbench::detail {
namespace {

using Clock = std::chrono::steady_clock;

// How often a wait looks at the stop flag: an interrupt ends an isolated trial this promptly.
constexpr int kStopPollMs = 20;

std::runtime_error SystemError(const std::string& what) {
  return std::runtime_error(fmt::format("{}: {}", what, std::strerror(errno)));
}

}  // namespace

void LineChannel::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool LineChannel::Send(const std::string& line) {
  std::string text = line;
  text += '\n';
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::send(fd_, data, left, MSG_NOSIGNAL);
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) return false;
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return true;
}

LineChannel::Status LineChannel::Receive(std::string& line,
                                         std::optional<Clock::time_point> deadline,
                                         const std::atomic<bool>* stop) {
  while (true) {
    const auto newline = buffer_.find('\n', scanned_);
    if (newline != std::string::npos) {
      line.assign(buffer_, 0, newline);
      buffer_.erase(0, newline + 1);
      scanned_ = 0;
      return Status::kLine;
    }
    scanned_ = buffer_.size();
    if (stop && stop->load(std::memory_order_relaxed)) return Status::kStopped;
    int wait_ms = stop ? kStopPollMs : -1;
    if (deadline) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return Status::kTimedOut;
      wait_ms = wait_ms < 0 ? static_cast<int>(std::min<long long>(left + 1, 1 << 30))
                            : static_cast<int>(std::min<long long>(left + 1, wait_ms));
    }
    pollfd poll_fd{fd_, POLLIN, 0};
    const int ready = ::poll(&poll_fd, 1, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw SystemError("poll on a trial worker");
    if (ready == 0) continue;
    char chunk[65536];
    const ssize_t got = ::recv(fd_, chunk, sizeof chunk, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return Status::kClosed;  // EOF, or ECONNRESET from a killed worker
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
}

WorkerProcess::WorkerProcess(const std::vector<std::string>& argv,
                             const std::vector<std::string>& environment) {
  if (argv.empty()) throw std::runtime_error("a trial worker needs a program to run");
  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
    throw SystemError("socketpair for a trial worker");
  }
  // Everything the child needs is built before fork: between fork and exec a child of a
  // multi-threaded process may make async-signal-safe calls only.
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  for (const auto& e : environment) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(sockets[0]);
    ::close(sockets[1]);
    throw SystemError("fork of a trial worker");
  }
  if (pid_ == 0) {
    ::setpgid(0, 0);
    // The worker dies with the thread that started it (a runner killed by SIGKILL leaves no
    // worker spinning in an endless trial); the check closes the race with an early death.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    if (sockets[1] == 3) {
      ::fcntl(3, F_SETFD, 0);
    } else if (::dup2(sockets[1], 3) < 0) {
      ::_exit(127);
    }
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGPIPE, SIG_DFL);
    ::execve(args[0], args.data(), env.data());
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also from the parent: whichever runs first, the group exists
  ::close(sockets[1]);
  channel_.Reset(sockets[0]);
}

void WorkerProcess::Kill() {
  channel_.Close();
  if (pid_ <= 0) return;
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);  // should the group not exist yet
  if (!reaped_) {
    while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
  }
  pid_ = -1;
}

std::string WorkerProcess::Reap(std::chrono::milliseconds grace) {
  channel_.Close();
  if (pid_ <= 0) return "ended";
  const auto deadline = Clock::now() + grace;
  while (!reaped_ && Clock::now() < deadline) {
    const pid_t done = ::waitpid(pid_, &status_, WNOHANG);
    if (done == pid_) {
      reaped_ = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const bool ended_alone = reaped_;
  Kill();  // what is left of its group, and the child itself if it lingers
  return ended_alone ? DescribeWaitStatus(status_) : "closed its channel and was killed";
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

}  // namespace trajbench::detail
