#include "trajbench/reference/clock.h"

#include <ctime>

namespace trajbench {

CpuClock::time_point CpuClock::now() noexcept {
  // Reading the process's CPU time is a system call that sums its threads, too slow for the
  // solvers' checks before every segment test; a thread reads it again only when half a
  // millisecond of wall time (the vDSO's steady clock, cheap) has passed since its last read,
  // so a deadline is passed by at most that.
  using Wall = std::chrono::steady_clock;
  thread_local Wall::time_point wall_read{};
  thread_local time_point cpu_read{};
  thread_local bool read = false;
  const Wall::time_point wall = Wall::now();
  if (read && wall - wall_read < std::chrono::microseconds(500)) return cpu_read;
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  wall_read = wall;
  cpu_read = time_point(duration(std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec));
  read = true;
  return cpu_read;
}

}  // namespace trajbench
