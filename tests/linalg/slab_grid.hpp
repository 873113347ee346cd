#pragma once
// A structured grid (poisson_grid.hpp) cut into slabs of z-layers, one per rank, as a
// distributed CsrPattern with halo cells, and a Poisson + upwind convection matrix on it: for
// the linalg MPI tests (every rank count builds the same global system).
#include "poisson_grid.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <vector>

namespace vtank::linalg::test {

/// Coefficients of the test matrix: Poisson (+2 per wall face) plus upwind convection c in +x,
/// +y, +z (a(n,o) −= c, a(o,o) += c).
struct Local {
  std::shared_ptr<const CsrPattern> pattern;
  std::unique_ptr<CsrMatrix> a;
  std::vector<double> b;
  GlobalIndex row_start = 0;
};

/// neumann: no wall terms and a right side without the constant 0.5 (a singular, closed-domain
/// system once the caller removes the mean of b).
inline Local build_slab(const GridFaces &g, int nx, int ny, int nz, double c, MPI_Comm comm,
                        int rank, int size, bool neumann = false) {
  const int k0 = nz * rank / size, k1 = nz * (rank + 1) / size;
  const GlobalIndex r0 = GlobalIndex{k0} * nx * ny, r1 = GlobalIndex{k1} * nx * ny;
  const auto n_owned = static_cast<Index>(r1 - r0);
  RowLayout layout;
  layout.comm = comm;
  layout.row_start = r0;
  layout.n_global = g.n_cells;
  std::map<GlobalIndex, Index> local;
  auto local_of = [&](GlobalIndex gi) {
    if (gi >= r0 && gi < r1)
      return static_cast<Index>(gi - r0);
    const auto [it, added] =
        local.emplace(gi, n_owned + static_cast<Index>(layout.halo_global.size()));
    if (added)
      layout.halo_global.push_back(gi);
    return it->second;
  };
  std::vector<Index> fo, fn;
  std::vector<std::size_t> global_face;
  auto owned = [&](Index gi) { return gi >= r0 && gi < r1; };
  for (std::size_t f = 0; f < g.owner.size(); ++f) {
    if (!owned(g.owner[f]) && !owned(g.neighbour[f]))
      continue;
    fo.push_back(local_of(g.owner[f]));
    fn.push_back(local_of(g.neighbour[f]));
    global_face.push_back(f);
  }
  Local l;
  l.row_start = r0;
  l.pattern = std::make_shared<CsrPattern>(n_owned, fo, fn, layout);
  l.a = std::make_unique<CsrMatrix>(l.pattern);
  l.a->set_zero();
  for (std::size_t f = 0; f < fo.size(); ++f) {
    l.a->add_face(static_cast<Index>(f), -1.0, -1.0 - c);
    if (fo[f] < n_owned)
      l.a->add_diag(fo[f], 1.0 + c);
    if (fn[f] < n_owned)
      l.a->add_diag(fn[f], 1.0);
  }
  l.b.resize(static_cast<std::size_t>(n_owned));
  for (Index i = 0; i < n_owned; ++i) {
    const GlobalIndex gi = r0 + i;
    const auto ii = static_cast<int>(gi % nx), jj = static_cast<int>(gi / nx % ny),
               kk = static_cast<int>(gi / (nx * ny));
    const int walls =
        (ii == 0) + (ii == nx - 1) + (jj == 0) + (jj == ny - 1) + (kk == 0) + (kk == nz - 1);
    l.a->add_diag(i, neumann ? 0.0 : 2.0 * walls);
    l.b[static_cast<std::size_t>(i)] =
        std::cos(0.13 * static_cast<double>(gi)) + (neumann ? 0.0 : 0.5);
  }
  return l;
}

} // namespace vtank::linalg::test
