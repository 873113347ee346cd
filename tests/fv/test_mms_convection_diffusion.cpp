// Order of accuracy of steady convection–diffusion (manufactured solution) on Cartesian,
// randomly distorted hex, tetrahedral and polyhedral meshes: second-order schemes ≥ 1.9,
// upwind ≈ 1 (Roache 2002, observed order from two grids with h ratio 2).
#include "mms.hpp"

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

class MmsOrder : public ::testing::TestWithParam<OrderCase> {};
TEST_P(MmsOrder, ObservedOrder) { check_order(GetParam()); }

// Second-order schemes: ≥ 1.9; upwind ≈ 1. Grids small enough for a sub-second suite
// (the 24 576-tetrahedra cases are in slow_mms_tetrahedral.cpp, label `slow`).
INSTANTIATE_TEST_SUITE_P(
    Fv, MmsOrder,
    ::testing::Values(OrderCase{MeshKind::cartesian, "central", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::cartesian, "linear", 8, 16, 1.9, 2.2},
                      OrderCase{MeshKind::cartesian, "linear_upwind", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::cartesian, "van_leer", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::cartesian, "limited_linear 1", 8, 16, 1.9, 2.3},
                      OrderCase{MeshKind::cartesian, "gamma 1", 8, 16, 1.9, 2.3},
                      OrderCase{MeshKind::cartesian, "upwind", 8, 16, 0.8, 1.2},
                      OrderCase{MeshKind::distorted, "central", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::distorted, "linear_upwind", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::distorted, "van_leer", 8, 16, 1.9, 2.5},
                      OrderCase{MeshKind::distorted, "upwind", 8, 16, 0.8, 1.2},
                      OrderCase{MeshKind::tetrahedral, "central", 4, 8, 1.9, 2.3},
                      OrderCase{MeshKind::polyhedral, "central", 3, 6, 1.9, 2.5},
                      OrderCase{MeshKind::dual, "linear_upwind", 8, 16, 1.9, 2.3}));

} // namespace
} // namespace vtank::fv::test
