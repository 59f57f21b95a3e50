#pragma once

#include <stdexcept>
#include <string>

namespace trajbench {

// The first of three levels of error (after Ceres): invalid user input (a spec, an option, a
// name, a point) is refused with an InputError before any work starts. Its message names the
// thing that is wrong, its value and the rule it breaks. The CLI maps it to exit code 2.
// A failing trial is recorded in its result; a broken internal invariant aborts.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace trajbench
