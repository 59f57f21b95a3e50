// The MPI interface (trajbench/harness/detail/mpi.h) over the Backend that EnableMpi()
// installs; without one nothing is ever launched, so the runner never takes the distributed
// path and Schedule and Serve are never reached.

#include "trajbench/harness/detail/mpi.h"

#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "trajbench/core/error.h"
#include "trajbench/core/parse.h"

namespace trajbench::mpi {
namespace {

const Backend* g_backend = nullptr;
bool g_started = false;  // by a Session, through g_backend

// The rank count a launcher announced (mpirun: OMPI_COMM_WORLD_SIZE; srun with PMI: PMI_SIZE),
// and the variable that says it; 1 when none does.
std::pair<int, const char*> LaunchedRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* text = std::getenv(name)) {
      if (const auto ranks = ParseInteger<int>(text); ranks && *ranks > 1) return {*ranks, name};
    }
  }
  return {1, nullptr};
}

}  // namespace

void SetBackend(const Backend* backend) { g_backend = backend; }

bool Built() { return g_backend != nullptr; }

Session::Session() {
  if (g_backend) {
    g_started = g_backend->start();
    return;
  }
  if (const auto [ranks, variable] = LaunchedRanks(); ranks > 1) {
    throw InputError(fmt::format(
        "started as one of {} MPI ranks ({}={}), but this program has no MPI, so every rank "
        "would run every trial: a program of your own needs trajbench::mpi "
        "(find_package(trajbench COMPONENTS mpi)) and a call of trajbench::EnableMpi() in main; "
        "a trajbench built with -DTRAJBENCH_MPI=OFF has none",
        ranks, variable, ranks));
  }
}

Session::~Session() {
  if (!g_started) return;
  g_started = false;
  g_backend->finish();
}

bool Active() { return g_started && g_backend->size() > 1; }
int Rank() { return Active() ? g_backend->rank() : 0; }
int Size() { return Active() ? g_backend->size() : 1; }

void Agree(std::exception_ptr local) {
  if (Active()) return g_backend->agree(local);
  if (local) std::rethrow_exception(local);
}

std::string Broadcast(const std::string& text) {
  return Active() ? g_backend->broadcast(text) : text;
}

bool Schedule(const std::vector<WireTask>& tasks, const std::atomic<bool>* stop,
              const std::function<void(const WireTask&, const TaskReply&)>& on_reply,
              const std::function<void(int, int)>& on_busy, ScheduleStats* stats) {
  if (!Active()) throw std::logic_error("mpi::Schedule outside a launch of several ranks");
  return g_backend->schedule(tasks, stop, on_reply, on_busy, stats);
}

void Serve(const std::function<TaskReply(const WireTask&)>& run, std::atomic<bool>* trial_stop,
           const std::atomic<bool>* signal) {
  if (!Active()) throw std::logic_error("mpi::Serve outside a launch of several ranks");
  g_backend->serve(run, trial_stop, signal);
}

}  // namespace trajbench::mpi
