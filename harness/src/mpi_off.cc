// trajbench::mpi in a build without MPI (-DTRAJBENCH_MPI=OFF): no backend, so a Session never
// starts MPI (and refuses a launch of several ranks).

#include "trajbench/harness/mpi.h"

namespace trajbench {

void EnableMpi() {}

}  // namespace trajbench
