// Tetrahedral meshes with 3 072 → 24 576 cells: a second each in Release, too slow for the
// unoptimised sanitizer build (label `slow`).
#include "mms.hpp"

namespace vtank::fv::test {
namespace {

class MmsOrderSlow : public ::testing::TestWithParam<OrderCase> {};
TEST_P(MmsOrderSlow, ObservedOrder) { check_order(GetParam()); }
INSTANTIATE_TEST_SUITE_P(
    FvSlow, MmsOrderSlow,
    ::testing::Values(OrderCase{MeshKind::tetrahedral, "linear_upwind", 8, 16, 1.9, 2.3},
                      OrderCase{MeshKind::tetrahedral, "upwind", 8, 16, 0.8, 1.2}));

} // namespace
} // namespace vtank::fv::test
