#include "trajbench/reference/clock.h"

#include <ctime>

namespace trajbench {

CpuClock::time_point CpuClock::now() noexcept {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return time_point(duration(std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec));
}

}  // namespace trajbench
