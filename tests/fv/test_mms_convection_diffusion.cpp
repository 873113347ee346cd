// Order of accuracy of steady convection–diffusion (manufactured solution) on Cartesian,
// randomly distorted hex, tetrahedral and polyhedral meshes: second-order schemes ≥ 1.9,
// upwind ≈ 1 (Roache 2002, observed order from two grids with h ratio 2).
#include "mms.hpp"

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

class MmsOrder : public ::testing::TestWithParam<OrderCase> {};
TEST_P(MmsOrder, ObservedOrder) { check_order(GetParam()); }

// Second-order schemes: ≥ 1.9; upwind ≈ 1. The two cheapest cases run under the sanitizers
// (label `unit`); the full table (Cartesian, distorted, tetrahedral, polyhedral, 2-D; all
// schemes) is in slow_mms_orders.cpp (label `slow`: ~5 s in Release, minutes under ASan).
INSTANTIATE_TEST_SUITE_P(
    Fv, MmsOrder,
    ::testing::Values(OrderCase{MeshKind::tetrahedral, "central", 4, 8, 1.9, 2.3},
                      OrderCase{MeshKind::polyhedral, "central", 3, 6, 1.9, 2.5}));

} // namespace
} // namespace vtank::fv::test
