// GoogleTest main for tests that run under mpiexec: MPI is initialised around the test run and
// only rank 0 prints; any failing rank makes the process (and so mpiexec) fail.
#include "vtank/par/communicator.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

int main(int argc, char **argv) {
  // Listing the tests (ctest discovery) needs no MPI, and must not trip leak checkers on it.
  bool listing = false;
  for (int i = 1; i < argc; ++i) {
    listing = listing || std::string(argv[i]) == "--gtest_list_tests";
  }
  std::optional<vtank::par::MpiSession> mpi;
  if (!listing) {
    mpi.emplace(&argc, &argv);
  }
  ::testing::InitGoogleTest(&argc, argv);
  const auto comm = vtank::par::Communicator::world();
  if (comm.rank() != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  // Every rank learns whether any rank failed, so that all exit with the same status.
  const auto any =
      comm.allreduce(static_cast<std::int64_t>(failed != 0), vtank::par::ReduceOp::max);
  return any != 0 ? 1 : 0;
}
