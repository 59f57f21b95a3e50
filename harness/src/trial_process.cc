#include "trial_process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <functional>
#include <system_error>

namespace trajbench::detail {
namespace {

using Clock = std::chrono::steady_clock;

// How often a wait looks at the stop flag: an interrupt ends an isolated trial this promptly.
constexpr std::chrono::milliseconds kStopPoll{20};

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
  std::function<bool()> stopped;
  if (stop) stopped = [stop] { return stop->load(std::memory_order_relaxed); };
  try {
    switch (reader_.Read(fd_, line, deadline, stopped, kStopPoll)) {
      case LineReader::Status::kLine:
        return Status::kLine;
      case LineReader::Status::kTimedOut:
        return Status::kTimedOut;
      case LineReader::Status::kStopped:
        return Status::kStopped;
      case LineReader::Status::kClosed:
      case LineReader::Status::kTooLong:  // not with this reader's limit
        return Status::kClosed;
    }
  } catch (const std::system_error& e) {
    throw std::runtime_error(fmt::format("trial worker: {}", e.what()));
  }
  return Status::kClosed;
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
  const bool started = child_.Start([&] {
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
  });
  if (!started) {
    ::close(sockets[0]);
    ::close(sockets[1]);
    throw SystemError("fork of a trial worker");
  }
  ::close(sockets[1]);
  channel_.Reset(sockets[0]);
}

void WorkerProcess::Kill() {
  channel_.Close();
  child_.KillAndReap();
}

std::string WorkerProcess::Reap(std::chrono::milliseconds grace) {
  channel_.Close();
  if (!child_.started()) return "ended";
  const bool ended_alone = child_.WaitReaped(grace);
  const int status = child_.status();
  Kill();  // what is left of its group, and the child itself if it lingers
  return ended_alone ? DescribeWaitStatus(status) : "closed its channel and was killed";
}

}  // namespace trajbench::detail
