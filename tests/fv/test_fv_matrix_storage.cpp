// FvMatrix storage: the boundary-condition diagonal kept only for the cells next to a boundary
// that carries a condition (FvMesh::boundary_cells()), and the off-diagonals kept in the
// caller's CsrMatrix (one copy). Both must give exactly the matrix of full per-cell / own storage
// on a mesh with every boundary-condition kind.
#include "mms.hpp"

#include "vtank/fv/fvm.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

/// Face flux of a swirling velocity, both signs on every patch [m³/s].
FaceScalars swirl_flux(const mesh::PolyMesh &m) {
  FaceScalars flux(uz(m.n_faces()));
  for (Index f = 0; f < m.n_faces(); ++f) {
    const Vec3 &x = m.face_centre(f);
    const Vec3 u(1.0 + x.y(), std::sin(3.0 * x.x()) - 0.2, 0.5 - x.x() * x.y());
    flux[uz(f)] = u.dot(m.face_area(f));
  }
  return flux;
}

/// A velocity-like field with a different condition kind on each patch (empty patches keep
/// theirs), values varying in space.
void set_conditions(VectorField &u, const FaceScalars &flux) {
  for (Index c = 0; c < u.fv_mesh().n_total_cells(); ++c) {
    const Vec3 &x = u.fv_mesh().mesh().cell_centre(c);
    u[c] = Vec3(x.x() * x.y(), 1.0 - x.z(), std::cos(x.x() + 2.0 * x.y()));
  }
  u.set_condition("xmin", std::make_unique<FixedValue<Vec3>>(Vec3(1.0, 0.2, -0.1)));
  u.set_condition("xmax", std::make_unique<InletOutlet<Vec3>>(Vec3(0.5, 0.0, 0.0), flux));
  u.set_condition("ymin", std::make_unique<Symmetry<Vec3>>());
  u.set_condition("ymax", std::make_unique<Mixed<Vec3>>(PatchValue<Vec3>(Vec3(0.3, 0.1, 0.0)),
                                                        PatchValue<Vec3>(Vec3(0.0, 1.0, 2.0)),
                                                        PatchValue<double>(0.4)));
  if (u.fv_mesh().mesh().find_patch("zmin") >= 0) {
    u.set_condition("zmin", std::make_unique<FixedGradient<Vec3>>(Vec3(0.1, -0.2, 0.3)));
    u.set_condition("zmax", std::make_unique<ZeroGradient<Vec3>>());
  }
  u.correct_boundary_conditions(0.0);
}

/// The momentum-like equation div(F u) − ν ∇²u, assembled as the flow solver does.
void assemble(FvMatrix<Vec3> &eqn, const FaceScalars &flux, const std::vector<Mat3> &grad) {
  const auto scheme = make_convection_scheme("linear_upwind");
  fvm::add_div(eqn, flux, *scheme, grad);
  fvm::add_laplacian(eqn, -0.05, LaplacianScheme{}, grad);
}

TEST(FvMatrixStorage, BoundaryCellsAreTheOwnersOfFacesWithAConditionOnly) {
  // 2-D: the front/back "empty" faces belong to every cell but carry no condition.
  const auto m2 = mesh::box_mesh(Vec3::Zero(), Vec3(2.0, 1.0, 0.1), {6, 4, 1},
                                 mesh::CellKind::hexahedra, {1.0, 1.0, 1.0}, true);
  const FvMesh fv2(m2);
  EXPECT_EQ(fv2.boundary_cells().size(), uz(2 * 6 + 2 * 4 - 4));
  for (const auto &m :
       {m2, mesh::distort_mesh(mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {5, 4, 3}), 0.15, 7u)}) {
    const FvMesh fv(m);
    std::set<Index> expected;
    for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
      const auto &patch = m.patches()[uz(p)];
      for (Index f = patch.start; f < patch.end(); ++f) {
        if (fv.is_empty_patch(p)) {
          EXPECT_EQ(fv.boundary_slot(f), -1);
          continue;
        }
        expected.insert(m.owner(f));
        ASSERT_GE(fv.boundary_slot(f), 0);
        EXPECT_EQ(fv.boundary_cells()[uz(fv.boundary_slot(f))], m.owner(f));
      }
    }
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), fv.boundary_cells().begin(),
                           fv.boundary_cells().end()));
  }
}

TEST(FvMatrixStorage, CompactBoundaryDiagonalAndSharedOffDiagonalsGiveTheSameMatrix) {
  const auto m =
      mesh::distort_mesh(mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {5, 4, 3}), 0.15, 11u);
  const FvMesh fv(m);
  ASSERT_TRUE(fv.one_entry_per_face());
  const auto flux = swirl_flux(m);
  VectorField u(fv, "U");
  set_conditions(u, flux);
  const auto grad = gradient(u, GradientScheme{});

  FvMatrix<Vec3> own(u);
  assemble(own, flux, grad);
  linalg::CsrMatrix csr(fv.pattern());
  FvMatrix<Vec3> shared(u, csr);
  ASSERT_TRUE(shared.shares_off_diag());
  assemble(shared, flux, grad);

  // Boundary diagonal: Σ over the cell's condition faces of F v_i (convection) and
  // −ν |S| g_i (diffusion), in the operators' order; zero (not stored) everywhere else.
  std::vector<Vec3> full(uz(m.n_cells()), Vec3::Zero());
  for (int term = 0; term < 2; ++term) {
    for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) {
      const auto &c = u.coeffs(f);
      full[uz(m.owner(f))] +=
          term == 0 ? Vec3(flux[uz(f)] * c.vi) : Vec3(-0.05 * m.face_area_magnitude(f) * c.gi);
    }
  }
  ASSERT_EQ(own.boundary_diag.size(), fv.boundary_cells().size());
  ASSERT_LT(fv.boundary_cells().size(), uz(m.n_cells())); // interior cells exist (5×4×3)
  for (std::size_t k = 0; k < fv.boundary_cells().size(); ++k) {
    EXPECT_EQ(own.boundary_diag[k], full[uz(fv.boundary_cells()[k])]) << "boundary cell " << k;
    EXPECT_EQ(shared.boundary_diag[k], own.boundary_diag[k]);
  }
  double bd_norm = 0.0;
  for (const auto &v : own.boundary_diag)
    bd_norm += v.norm();
  EXPECT_GT(bd_norm, 0.0);

  // Off-diagonals: the same numbers, in the CsrMatrix at the pattern's face positions.
  const auto &pat = *fv.pattern();
  const auto vals = std::as_const(csr).values();
  for (std::size_t i = 0; i < own.n_off_diag(); ++i) {
    EXPECT_EQ(shared.upper(i), own.upper(i)) << "face " << i;
    EXPECT_EQ(shared.lower(i), own.lower(i)) << "face " << i;
    EXPECT_EQ(vals[static_cast<std::size_t>(pat.upper_pos(static_cast<Index>(i)))], own.upper(i));
  }
  EXPECT_EQ(shared.diag, own.diag);
  EXPECT_EQ(shared.source, own.source);

  // A ψ through each storage, against b − A ψ written out with the full per-cell diagonal.
  const auto r_own = own.residual(), r_shared = shared.residual();
  const auto faces = fv.coupled_faces();
  double worst = 0.0, scale = 0.0;
  for (std::size_t c = 0; c < r_own.size(); ++c) {
    Vec3 r = own.source[c] - own.diag[c] * u[static_cast<Index>(c)] -
             full[c].cwiseProduct(u[static_cast<Index>(c)]);
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const Index o = m.owner(faces[i]), n = fv.nbr(faces[i]);
      if (uz(o) == c)
        r -= own.upper(i) * u[n];
      if (uz(n) == c)
        r -= own.lower(i) * u[o];
    }
    EXPECT_EQ(r_shared[c], r_own[c]);
    worst = std::max(worst, (r - r_own[c]).norm());
    scale = std::max(scale, r.norm());
  }
  EXPECT_LT(worst, 1e-12 * scale);

  // A copy owns its coefficients; the shared matrix follows its CsrMatrix.
  const FvMatrix<Vec3> copy = shared;
  EXPECT_FALSE(copy.shares_off_diag());
  csr.set_zero();
  EXPECT_EQ(copy.upper(0), own.upper(0));
  EXPECT_EQ(shared.upper(0), 0.0);
  EXPECT_NE(own.upper(0), 0.0);
}

TEST(FvMatrixStorage, AComponentLeftOutGetsNoExplicitFaceCorrections) {
  // A distorted mesh (non-orthogonal: the Laplacian's correction is active) and a field whose
  // every component varies, so that each scheme's deferred correction is non-zero.
  const auto m =
      mesh::distort_mesh(mesh::box_mesh(Vec3::Zero(), Vec3::Ones(), {5, 4, 3}), 0.15, 13u);
  const FvMesh fv(m);
  const auto flux = swirl_flux(m);
  VectorField u(fv, "U");
  set_conditions(u, flux);
  const auto grad = gradient(u, GradientScheme{});
  for (const char *name : {"central", "linear_upwind", "van_leer"}) {
    const auto scheme = make_convection_scheme(name);
    FvMatrix<Vec3> all(u), without_z(u);
    without_z.assembled_components = {true, true, false};
    for (auto *eqn : {&all, &without_z}) {
      fvm::add_div(*eqn, flux, *scheme, grad);
      fvm::add_laplacian(*eqn, -0.05, LaplacianScheme{}, grad);
    }
    // The matrix and the assembled components' sources are those of the full assembly, bit
    // for bit; the left-out component's source lacks the coupled faces' corrections.
    EXPECT_EQ(without_z.diag, all.diag) << name;
    EXPECT_EQ(without_z.boundary_diag, all.boundary_diag) << name;
    for (std::size_t i = 0; i < all.n_off_diag(); ++i) {
      ASSERT_EQ(without_z.upper(i), all.upper(i)) << name;
      ASSERT_EQ(without_z.lower(i), all.lower(i)) << name;
    }
    double z_difference = 0.0;
    for (std::size_t c = 0; c < all.source.size(); ++c) {
      ASSERT_EQ(without_z.source[c].x(), all.source[c].x()) << name << " cell " << c;
      ASSERT_EQ(without_z.source[c].y(), all.source[c].y()) << name << " cell " << c;
      z_difference = std::max(z_difference, std::abs(without_z.source[c].z() - all.source[c].z()));
    }
    EXPECT_GT(z_difference, 1e-6) << name;
    // Kept through set_zero() and copies.
    without_z.set_zero();
    const FvMatrix<Vec3> copy = without_z;
    EXPECT_FALSE(copy.assembled_components[2]);
  }
}

TEST(FvMatrixStorage, TwoFacesBetweenTheSameCellsKeepOwnOffDiagonals) {
  // Two hexahedra whose common quadrilateral is split into two triangles: two faces, one
  // matrix entry pair, so the off-diagonals cannot live in the CsrMatrix.
  const auto box = mesh::box_mesh(Vec3::Zero(), Vec3(2.0, 1.0, 1.0), {2, 1, 1});
  ASSERT_EQ(box.n_internal_faces(), 1);
  const auto q = box.face_points(0);
  std::vector<Index> offsets{0, 3, 6}, points{q[0], q[1], q[2], q[0], q[2], q[3]};
  std::vector<Index> owner{box.owner(0), box.owner(0)}, nbr{box.neighbour(0), box.neighbour(0)};
  std::vector<mesh::Patch> patches = box.patches();
  for (auto &p : patches)
    p.start += 1;
  for (Index f = 1; f < box.n_faces(); ++f) {
    for (Index v : box.face_points(f))
      points.push_back(v);
    offsets.push_back(static_cast<Index>(points.size()));
    owner.push_back(box.owner(f));
  }
  const mesh::PolyMesh m(box.points(), offsets, points, owner, nbr, patches, 2);
  const FvMesh fv(m);
  EXPECT_FALSE(fv.one_entry_per_face());
  ScalarField t(fv, "T", 1.0);
  t.set_all_conditions([] { return std::make_unique<ZeroGradient<double>>(); });
  t.set_condition("xmin", std::make_unique<FixedValue<double>>(0.0));
  t.correct_boundary_conditions(0.0);
  linalg::CsrMatrix csr(fv.pattern());
  EXPECT_THROW(FvMatrix<double>(t, csr), RunError);
  // Own storage: each half face has its own coefficient Γ |S_f| / |d| (|d| = 1, |S_f| = 0.5).
  const auto lap = fvm::laplacian(2.0, t);
  ASSERT_EQ(lap.n_off_diag(), 2U);
  EXPECT_DOUBLE_EQ(lap.upper(0), 1.0);
  EXPECT_DOUBLE_EQ(lap.upper(1), 1.0);
  EXPECT_DOUBLE_EQ(lap.diag[1], -2.0);
}

} // namespace
} // namespace vtank::fv::test
