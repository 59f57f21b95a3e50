#include "interrupt.h"

#include <csignal>
#include <unistd.h>

namespace trajbench::cli {
namespace {

std::atomic<bool> interrupted{false};

extern "C" void OnSignal(int signal) {
  if (interrupted.exchange(true)) _exit(128 + signal);
  constexpr char kMessage[] = "\ninterrupted: stopping (finished trials are kept; Ctrl-C again to quit at once)\n";
  [[maybe_unused]] const auto ignored = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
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

}  // namespace trajbench::cli
