// CSR pattern from face addressing: sorted rows, diagonal and face positions, merged duplicates,
// halo columns in the off-diagonal block.
#include "poisson_grid.hpp"
#include "vtank/core/error.hpp"

#include <gtest/gtest.h>

namespace vtank::linalg {
namespace {

TEST(CsrPattern, StructuredGridHasSevenPointRows) {
  const auto g = test::grid_faces(4, 3, 5);
  const CsrPattern p(g.n_cells, g.owner, g.neighbour);
  EXPECT_EQ(p.nnz(), g.n_cells + 2 * static_cast<std::int64_t>(g.owner.size()));
  for (Index i = 0; i < p.n_rows(); ++i) {
    const auto rp = p.row_ptr();
    for (auto k = rp[static_cast<std::size_t>(i)] + 1; k < rp[static_cast<std::size_t>(i) + 1]; ++k)
      ASSERT_LT(p.global_col(k - 1), p.global_col(k));
    EXPECT_EQ(p.local_cols()[static_cast<std::size_t>(p.diag_pos(i))], i);
  }
  for (Index f = 0; f < p.n_faces(); ++f) {
    EXPECT_EQ(p.local_cols()[static_cast<std::size_t>(p.upper_pos(f))],
              g.neighbour[static_cast<std::size_t>(f)]);
    EXPECT_EQ(p.local_cols()[static_cast<std::size_t>(p.lower_pos(f))],
              g.owner[static_cast<std::size_t>(f)]);
  }
  // A serial pattern stores no second (global) copy of its columns: global == local.
  EXPECT_TRUE(p.global_cols().empty());
  for (std::int64_t k = 0; k < p.nnz(); ++k)
    ASSERT_EQ(p.global_col(k), p.local_cols()[static_cast<std::size_t>(k)]);
}

TEST(CsrPattern, DuplicateFacesMergeAndAccumulate) {
  const std::vector<Index> o{0, 0, 1}, n{1, 1, 2};
  auto p = std::make_shared<CsrPattern>(3, o, n);
  EXPECT_EQ(p->nnz(), 7);
  CsrMatrix a(p);
  a.add_face(0, -1.0, -2.0);
  a.add_face(1, -1.0, -2.0);
  std::vector<double> x{0.0, 1.0, 0.0}, y(3);
  a.multiply(x, y);
  EXPECT_DOUBLE_EQ(y[0], -2.0);
}

TEST(CsrPattern, HaloColumnsGoToOffDiagonalBlock) {
  // Two owned cells (global 10, 11) and one halo cell (global 3).
  RowLayout layout;
  layout.row_start = 10;
  layout.n_global = 20;
  layout.halo_global = {3};
  const std::vector<Index> o{0, 1}, n{1, 2};
  const CsrPattern p(2, o, n, layout);
  EXPECT_EQ(p.d_nnz()[0], 2);
  EXPECT_EQ(p.o_nnz()[0], 0);
  EXPECT_EQ(p.d_nnz()[1], 2);
  EXPECT_EQ(p.o_nnz()[1], 1);
  EXPECT_EQ(p.global_cols()[2], 3); // row 1 sorted by global index: 3, 10, 11
  EXPECT_EQ(p.global_col(2), 3);
  EXPECT_EQ(p.local_cols()[2], 2); // the halo cell
  EXPECT_EQ(p.upper_pos(1), 2);    // a(1, halo) sits at the halo column of row 1
  EXPECT_EQ(p.lower_pos(1), -1);   // the halo row is not assembled here
}

TEST(CsrPattern, InvalidFaceIsRejected) {
  const std::vector<Index> o{0}, n{0};
  EXPECT_THROW(CsrPattern(2, o, n), RunError);
}

} // namespace
} // namespace vtank::linalg
