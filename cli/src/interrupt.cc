#include "interrupt.h"

#include <unistd.h>

#include <csignal>

namespace trajbench::cli {
namespace {

std::atomic<bool> interrupted{false};
std::atomic<int> first_signal{0};

extern "C" void OnSignal(int signal) {
  int none = 0;  // the first signal decides the exit code; recorded before the flag is seen
  first_signal.compare_exchange_strong(none, signal);
  if (interrupted.exchange(true)) _exit(128 + signal);
  if (signal == SIGTERM) {
    constexpr char kMessage[] = "\nterminated: stopping (finished trials are kept)\n";
    [[maybe_unused]] const auto ignored = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  } else {
    constexpr char kMessage[] =
        "\ninterrupted: stopping (finished trials are kept; Ctrl-C again to quit at once)\n";
    [[maybe_unused]] const auto ignored = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  }
}

}  // namespace

const std::atomic<bool>* InstallInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return &interrupted;
}

int InterruptedExitCode() { return 128 + (first_signal.load() ? first_signal.load() : SIGINT); }

const char* InterruptedReason() {
  return first_signal.load() == SIGTERM ? "terminated" : "stopped";
}

}  // namespace trajbench::cli
