#pragma once

#include <chrono>

namespace trajbench {

// The reference solvers' clock: the CPU time of the process, its threads together. A time
// limit then buys the same work on a loaded machine as on an idle one, and on one thread it is
// a limit on CPU time.
struct CpuClock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<CpuClock>;
  static constexpr bool is_steady = true;
  static time_point now() noexcept;
};

}  // namespace trajbench
