#pragma once

#include <stdexcept>
#include <string>

namespace trajbench {

// The first of three levels of error (after Ceres): invalid user input (a spec, an option, a
// name, a point, a broken result folder) is refused with an InputError before any work
// starts. Its message names the thing that is wrong, its value and the rule it breaks. The CLI
// maps it to exit code 2. A failing trial is recorded in its result; a broken internal
// invariant aborts (the CLI reports any other exception as an internal error, exit 70).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A file or folder that cannot be read, created, written or locked although the input naming
// it is well formed: a folder that is not writable, a path that is a file, a full disk, a
// result folder held by another run. Its message names the path and the reason. The CLI maps
// it to exit code 3.
class IoError : public std::runtime_error {
 public:
  explicit IoError(const std::string& message) : std::runtime_error(message) {}
};

// The process exit codes of the CLI (docs/experiments.md, The command line).
inline constexpr int kExitTrialsFailed = 1;    // some trials failed; they are recorded
inline constexpr int kExitInputError = 2;      // InputError, or a malformed command line
inline constexpr int kExitIoError = 3;         // IoError
inline constexpr int kExitInternalError = 70;  // a broken invariant (EX_SOFTWARE of sysexits.h)

}  // namespace trajbench
