// Kovasznay flow (Re 40, SIMPLE) on the split-hex checkerboard polyhedra with hanging faces,
// m = 4 → 8 (864 → 3 456 cells; m = 16 in long_verification_orders.cpp), with the
// skewness-corrected Gauss gradient: the plain Gauss linear gradient is not consistent on these
// faces (tests/fv/test_gradient.cpp) and gave u L2 order 1.22 here. Bar on the pair: velocity L2
// and L∞ ≥ 1.6, pressure L2 ≥ 1.0, interior pressure L∞ (cells ≥ 0.125 from the sides) ≥ 1.8
// (measured 1.98, 1.93, 1.58, 2.10). Label `slow`: about 4 s CPU in Release.
#include "verification/checks.hpp"

namespace vtank::flow::verification {
namespace {

TEST(KovasznayOrderSlow, PolyhedralSkewCorrectedGradient) {
  const auto levels = kovasznay_sequence(
      {.kind = MeshKind::polyhedral, .gradient = "gauss_skew_corrected"}, {4, 8});
  report("kovasznay polyhedral simple gauss_skew_corrected (slow)", levels);
  expect_orders(levels, {.u_l2 = 1.6, .u_linf = 1.6, .p_l2 = 1.0});
  const auto o = orders(levels);
  EXPECT_GE(o.p_linf_interior.back(), 1.8) << "interior pressure Linf order";
}

} // namespace
} // namespace vtank::flow::verification
