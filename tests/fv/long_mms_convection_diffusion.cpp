// Observed order on finer grids (label `long`: a few seconds per case).
//   ctest --test-dir build -L long -R MmsOrderLong
#include "mms.hpp"

namespace vtank::fv::test {
namespace {

// Finer grids (a few seconds each): the median-dual polyhedra reach 1.9 with central
// differencing only from n = 16 (1.83 at 8 → 16).
class MmsOrderLong : public ::testing::TestWithParam<OrderCase> {};
TEST_P(MmsOrderLong, ObservedOrder) { check_order(GetParam()); }
INSTANTIATE_TEST_SUITE_P(
    FvLong, MmsOrderLong,
    ::testing::Values(OrderCase{MeshKind::dual, "central", 16, 24, 1.9, 2.3},
                      OrderCase{MeshKind::tetrahedral, "central", 8, 16, 1.9, 2.3},
                      OrderCase{MeshKind::cartesian, "central", 16, 32, 1.9, 2.3},
                      OrderCase{MeshKind::distorted, "central", 16, 32, 1.9, 2.3},
                      OrderCase{MeshKind::polyhedral, "central", 6, 12, 1.9, 2.5}));

} // namespace
} // namespace vtank::fv::test
