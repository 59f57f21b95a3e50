// The MPI interface without a backend (trajbench::mpi is not linked into the tests): nothing is
// launched, and a launch of several ranks is refused rather than run once per rank.
#include "trajbench/harness/detail/mpi.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "tests/support/test_support.h"
#include "trajbench/core/error.h"

namespace trajbench::mpi {
namespace {

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { setenv(name, value, 1); }
  ~ScopedEnv() { unsetenv(name_); }

 private:
  const char* name_;
};

TEST(Mpi, WithoutABackendNothingIsLaunched) {
  EXPECT_FALSE(Built());
  const Session session;
  EXPECT_FALSE(Active());
  EXPECT_EQ(Rank(), 0);
  EXPECT_EQ(Size(), 1);
  EXPECT_EQ(Broadcast("spec"), "spec");
  EXPECT_NO_THROW(Agree(nullptr));
  EXPECT_THROW(Agree(std::make_exception_ptr(InputError("bad"))), InputError);
}

TEST(Mpi, WithoutABackendALaunchOfSeveralRanksIsRefused) {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const ScopedEnv launched(variable, "3");
    const std::string error = test_support::ErrorOf([] { const Session session; });
    EXPECT_NE(error.find(std::string("started as one of 3 MPI ranks (") + variable + "=3)"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("trajbench::EnableMpi()"), std::string::npos) << error;
  }
  const ScopedEnv one("OMPI_COMM_WORLD_SIZE", "1");  // mpirun -np 1: a plain run
  EXPECT_NO_THROW({ const Session session; });
}

}  // namespace
}  // namespace trajbench::mpi
