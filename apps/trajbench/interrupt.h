#pragma once

#include <atomic>

namespace trajbench::cli {

// Installs a SIGINT/SIGTERM handler that sets the returned flag (runs poll it and stop at the
// next evaluation). A second Ctrl-C ends the process at once.
const std::atomic<bool>* InstallInterruptHandler();

inline constexpr int kInterruptedExitCode = 130;  // 128 + SIGINT, as shells report it

}  // namespace trajbench::cli
