// FvMesh geometry that is recomputed on demand (d_f, k_f) rather than stored: the over-relaxed
// split S_f = d_f |S_f|²/(d_f·S_f) + k_f holds face by face (Jasak 1996), k_f ⟂ S_f, k_f = 0 on
// an orthogonal mesh, and the serial matrix numbering is the identity.
#include "mms.hpp"

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

TEST(FvMesh, OverRelaxedSplitHoldsOnEveryFace) {
  for (auto kind : {MeshKind::distorted, MeshKind::tetrahedral, MeshKind::polyhedral}) {
    const auto m = unit_cube(kind, 4);
    const FvMesh fv(m);
    double worst_split = 0.0, worst_perp = 0.0, worst_coeff = 0.0;
    for (Index f = 0; f < m.n_faces(); ++f) {
      const Vec3 &s = m.face_area(f);
      const Vec3 d = fv.delta(f);
      const Index n = fv.nbr(f);
      const Vec3 expected_d =
          (n >= 0 ? m.cell_centre(n) : m.face_centre(f)) - m.cell_centre(m.owner(f));
      ASSERT_EQ(d, expected_d) << to_string(kind) << " face " << f;
      const Vec3 k = fv.correction(f);
      const double s2 = s.squaredNorm();
      worst_split = std::max(worst_split, (d * (s2 / d.dot(s)) + k - s).norm() / std::sqrt(s2));
      worst_perp = std::max(worst_perp, std::abs(k.dot(s)) / s2);
      worst_coeff =
          std::max(worst_coeff, std::abs(fv.delta_coeff(f) * d.dot(s) / std::sqrt(s2) - 1.0));
    }
    EXPECT_LT(worst_split, 1e-14) << to_string(kind);
    EXPECT_LT(worst_perp, 1e-13) << to_string(kind);
    EXPECT_LT(worst_coeff, 1e-14) << to_string(kind);
  }
}

TEST(FvMesh, CorrectionVanishesOnOrthogonalMeshAndRowsAreIdentityInSerial) {
  const auto m = unit_cube(MeshKind::cartesian, 3);
  const FvMesh fv(m);
  for (Index f = 0; f < m.n_faces(); ++f)
    ASSERT_LT(fv.correction(f).norm(), 1e-12 * m.face_area_magnitude(f)) << "face " << f;
  for (Index c = 0; c < m.n_cells(); ++c)
    ASSERT_EQ(fv.matrix_row(c), c);
  EXPECT_EQ(fv.pattern()->n_rows(), m.n_cells());
  EXPECT_TRUE(fv.pattern()->layout().halo_global.empty());
}

} // namespace
} // namespace vtank::fv::test
