// The finest verification sequences, for the tables of docs/flow-verification.md (label `long`,
// about 20 minutes in Release on one core). Run with
//   VTANK_VERIFICATION_CSV=$PWD/verification.csv ctest -L long -R OrderLong --output-on-failure
// and plot with tests/flow/verification/plot_orders.py verification.csv.
// Bars on the finest pair as in the slow tests (velocity L2 / L∞ ≥ 1.8 Cartesian, ≥ 1.6 otherwise).
#include "verification/checks.hpp"

namespace vtank::flow::verification {
namespace {

TEST(KovasznayOrderLong, Cartesian) {
  const auto levels = kovasznay_sequence({.kind = MeshKind::cartesian}, {4, 8, 16, 32});
  report("kovasznay cartesian simple (long)", levels);
  expect_orders(levels, {.u_l2 = 1.8, .u_linf = 1.8, .p_l2 = 1.5});
}

TEST(KovasznayOrderLong, Wavy) {
  const auto levels = kovasznay_sequence({.kind = MeshKind::wavy}, {4, 8, 16, 32});
  report("kovasznay wavy simple (long)", levels);
  expect_orders(levels, {.u_l2 = 1.6, .u_linf = 1.6, .p_l2 = 1.4});
}

TEST(KovasznayOrderLong, Triangles) {
  const auto levels = kovasznay_sequence({.kind = MeshKind::triangles}, {4, 8, 16, 32});
  report("kovasznay triangles simple (long)", levels);
  expect_orders(levels, {.u_l2 = 1.6, .u_linf = 1.6, .p_l2 = 1.4});
}

// Split-hex polyhedra with hanging faces (864 → 13 824 cells): the line PN of each coarse–fine face
// misses the face centre, so the plain Gauss linear gradient (the solver default) is O(1) wrong
// there and u L2 falls to order 1.22 / 0.66; with the skewness-corrected Gauss gradient (fv
// gauss_skew_corrected, tests/fv/slow_mms_polyhedral.cpp) u L2 1.98 / 1.99.
TEST(KovasznayOrderLong, Polyhedral) {
  const auto levels = kovasznay_sequence(
      {.kind = MeshKind::polyhedral, .gradient = "gauss_skew_corrected"}, {4, 8, 16});
  report("kovasznay polyhedral simple gauss_skew_corrected (long)", levels);
  expect_orders(levels, {.u_l2 = 1.6, .u_linf = 1.6, .p_l2 = 1.0});
}

// The same checkerboard one cell thick (self-similar under refinement; 480 → 7 680 cells).
TEST(KovasznayOrderLong, PolyhedralSlab) {
  const auto levels = kovasznay_sequence(
      {.kind = MeshKind::polyhedral_slab, .gradient = "gauss_skew_corrected"}, {4, 8, 16});
  report("kovasznay polyhedral_slab simple gauss_skew_corrected (long)", levels);
  expect_orders(levels, {.u_l2 = 1.6, .u_linf = 1.6, .p_l2 = 1.0});
}

TEST(TaylorGreenOrderLong, SpaceTriangles) {
  const auto levels =
      // Relaxed non-final outer iterations, as the wavy-mesh test: unrelaxed ones diverge on
      // the 64² triangle mesh (docs/flow-verification.md, V8); converged, so the result does
      // not depend on them.
      taylor_green_space(
          {.kind = MeshKind::triangles, .dt = 0.005, .t_end = 0.1, .relax_u = 0.8, .relax_p = 0.5},
          {16, 32, 64});
  report("taylor-green space triangles bdf2 (long)", levels);
  expect_orders(levels, {.u_l2 = 1.6, .u_linf = 1.6, .p_l2 = 1.4});
}

TEST(TaylorGreenOrderLong, SpaceCartesian) {
  const auto levels = taylor_green_space({.kind = MeshKind::cartesian, .dt = 0.005, .t_end = 0.1},
                                         {16, 32, 64, 128});
  report("taylor-green space cartesian bdf2 (long)", levels);
  expect_orders(levels, {.u_l2 = 1.8, .u_linf = 1.8, .p_l2 = 1.8});
}

TEST(TaylorGreenOrderLong, TimeBdf2AndEuler) {
  for (const char *scheme : {"bdf2", "euler"}) {
    const TaylorGreenRun run{.n = 64, .nu = 0.05, .time_scheme = scheme, .dt = 0.1, .t_end = 0.4};
    const auto levels = taylor_green_time(run, 5);
    const bool bdf2 = std::string(scheme) == "bdf2";
    expect_time_order(std::string("taylor-green time pimple ") + scheme + " 64^2 nu 0.05 (long)",
                      levels, run.kind, run.n, bdf2 ? 1.9 : 0.9, bdf2 ? 2.2 : 1.1);
  }
}

} // namespace
} // namespace vtank::flow::verification
