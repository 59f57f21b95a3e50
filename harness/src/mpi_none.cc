// The MPI interface in a build without MPI (TRAJBENCH_MPI=OFF): nothing is ever launched, so
// the runner never takes the distributed path and these are never reached past Active().

#include <stdexcept>

#include "trajbench/harness/detail/mpi.h"

namespace trajbench::mpi {

bool Built() { return false; }
Session::Session() = default;
Session::~Session() = default;
bool Active() { return false; }
int Rank() { return 0; }
int Size() { return 1; }
void Agree(std::exception_ptr local) {
  if (local) std::rethrow_exception(local);
}
std::string Broadcast(const std::string& text) { return text; }
bool Schedule(const std::vector<WireTask>&, const std::atomic<bool>*,
              const std::function<void(const WireTask&, const TaskReply&)>&,
              const std::function<void(int, int)>&, ScheduleStats*) {
  throw std::logic_error("mpi::Schedule in a build without MPI");
}
void Serve(const std::function<TaskReply(const WireTask&)>&) {
  throw std::logic_error("mpi::Serve in a build without MPI");
}

}  // namespace trajbench::mpi
