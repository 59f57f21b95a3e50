#pragma once

#include <atomic>

namespace trajbench::cli {

// Installs a SIGINT/SIGTERM handler that sets the returned flag (runs poll it and stop at the
// next evaluation). A second signal ends the process at once.
const std::atomic<bool>* InstallInterruptHandler();

// The exit code of a run the handler stopped: 128 + the signal, as shells and schedulers read
// it: 130 for Ctrl-C (SIGINT), 143 for SIGTERM.
int InterruptedExitCode();
// "stopped" (Ctrl-C) or "terminated" (SIGTERM), for the closing message.
const char* InterruptedReason();

}  // namespace trajbench::cli
