// Communicator collectives and a ring halo exchange; run serially and on 2 and 4 ranks.
#include "vtank/par/communicator.hpp"
#include "vtank/par/halo.hpp"

#include <gtest/gtest.h>

namespace vtank::par {
namespace {

TEST(Communicator, ReductionsAndGathers) {
  const auto comm = Communicator::world();
  const int n = comm.size();
  const int r = comm.rank();
  EXPECT_EQ(comm.sum(static_cast<double>(r)), n * (n - 1) / 2.0);
  EXPECT_EQ(comm.min(static_cast<double>(r + 5)), 5.0);
  EXPECT_EQ(comm.max(static_cast<double>(r)), n - 1.0);
  EXPECT_EQ(comm.sum(std::int64_t{1}), n);
  std::vector<double> v{1.0 * r, 2.0};
  comm.allreduce(std::span<double>(v), ReduceOp::sum);
  EXPECT_EQ(v[1], 2.0 * n);
  const std::vector<std::int64_t> mine(static_cast<std::size_t>(r + 1), r);
  const auto all = comm.allgatherv(mine);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(n * (n + 1) / 2));
  EXPECT_EQ(all.back(), n - 1);
  std::vector<std::int32_t> b{r == 0 ? 42 : -1};
  comm.broadcast(std::span<std::int32_t>(b));
  EXPECT_EQ(b[0], 42);
  const auto gathered = comm.gather(1.0 * r);
  EXPECT_EQ(gathered.size(), comm.is_root() ? static_cast<std::size_t>(n) : 0U);
  comm.barrier();
  const auto serial = Communicator::serial();
  EXPECT_EQ(serial.size(), 1);
  EXPECT_EQ(serial.sum(3.0), 3.0);
}

TEST(HaloPattern, RingExchangeDeliversNeighbourValues) {
  // Each rank owns 2 cells (values 10 r, 10 r + 1) and has 2 halo slots: the last cell of the
  // previous rank and the first cell of the next one (periodic ring; in serial, itself).
  const auto comm = Communicator::world();
  const int n = comm.size();
  const int r = comm.rank();
  const int prev = (r + n - 1) % n;
  const int next = (r + 1) % n;
  std::vector<HaloNeighbour> nbs;
  if (n == 1) {
    nbs.push_back({0, {1, 0}, {2, 3}});
  } else if (n == 2) {
    nbs.push_back({next, {1, 0}, {2, 3}}); // prev == next: one message carries both cells
  } else {
    nbs.push_back({prev, {0}, {2}});
    nbs.push_back({next, {1}, {3}});
  }
  const HaloPattern halo(comm, nbs);
  std::vector<double> field{10.0 * r, 10.0 * r + 1, -1, -1};
  halo.exchange(field);
  EXPECT_EQ(field[2], 10.0 * prev + 1);
  EXPECT_EQ(field[3], 10.0 * next);
  // Three components per cell.
  std::vector<double> vec{1.0 * r, 2.0 * r, 3.0 * r, 0, 0, 0, -1, -1, -1, -1, -1, -1};
  halo.exchange(vec, 3);
  EXPECT_EQ(vec[6], 0.0); // the previous rank's cell 1
  EXPECT_EQ(vec[9], 1.0 * next);
  EXPECT_EQ(vec[11], 3.0 * next);
}

} // namespace
} // namespace vtank::par
