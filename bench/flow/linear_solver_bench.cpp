// Linear-solver micro-benchmark on SIMPLE-like systems (never a test): a sequence of pressure-like
// (7-point Laplacian, varying coefficients, slowly drifting) or momentum-like (Laplacian + upwind
// convection + relaxed diagonal) matrices on an n³ grid, solved to SIMPLE's stopping rule.
//   linear_solver_bench p|u N SOLVES [solver.key=value ...]
//   linear_solver_bench mesh POLYMESH_CASE SOLVES [solver.key=value ...]
// "mesh": the pressure Laplacian of an OpenFOAM mesh (e.g. the pitzDaily 3-D case that
// flow_vs_openfoam.sh / foam_cases.sh build): face coefficients |S_f|²/(d·S_f) scaled by a
// drifting 1:10 factor per solve (like SIMPLEC's 1/(a_P − H1) weights), fixed value on the patch
// "outlet" (none: a closed domain, right side made zero-mean), zero gradient elsewhere. Prints CPU
// seconds per solve (set-up included), the wall seconds of set-up and iterations per solve
// (SolveReport), and iterations per solve. PETSC_OPTIONS="-vtank_..." tunes the preconditioner
// (e.g. -vtank_pc_hypre_boomeramg_relax_type_all symmetric-SOR/Jacobi).
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/par/communicator.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace vtank;
using namespace vtank::linalg;

namespace {

/// The pressure-like Laplacian of an OpenFOAM mesh, solved SOLVES times (see the file comment).
int mesh_bench(const std::string &path, int solves, const SolverOptions &o) {
  const mesh::PolyMesh m = mesh::read_foam_mesh(path);
  const Index nf = m.n_internal_faces();
  std::vector<Index> owner(m.owners().begin(), m.owners().begin() + nf), neighbour(owner.size());
  std::vector<double> coeff(owner.size());
  for (Index f = 0; f < nf; ++f) {
    neighbour[static_cast<std::size_t>(f)] = m.neighbour(f);
    const auto d = m.cell_centre(m.neighbour(f)) - m.cell_centre(m.owner(f));
    coeff[static_cast<std::size_t>(f)] = m.face_area(f).squaredNorm() / d.dot(m.face_area(f));
  }
  const Index out = m.find_patch("outlet");
  std::vector<std::pair<Index, double>> fixed;
  if (out >= 0) {
    const auto &pt = m.patches()[static_cast<std::size_t>(out)];
    for (Index f = pt.start; f < pt.end(); ++f)
      fixed.emplace_back(m.owner(f), m.face_area_magnitude(f) /
                                         (m.face_centre(f) - m.cell_centre(m.owner(f))).norm());
  }
  const auto pattern = std::make_shared<CsrPattern>(m.n_cells(), owner, neighbour);
  CsrMatrix a(pattern);
  LinearSolver solver(o);
  std::vector<double> b(static_cast<std::size_t>(m.n_cells())), x(b.size(), 0.0);
  double cpu = 0.0, setup = 0.0, iterate = 0.0;
  long iterations = 0;
  for (int s = 0; s < solves; ++s) {
    a.set_zero();
    const double drift = 1.0 + 0.02 * s;
    for (Index f = 0; f < nf; ++f) {
      const double w = drift * (1.0 + 9.0 * std::pow(std::sin(0.01 * static_cast<double>(f)), 2));
      const double c = w * coeff[static_cast<std::size_t>(f)];
      a.add_face(f, -c, -c);
      a.add_diag(owner[static_cast<std::size_t>(f)], c);
      a.add_diag(neighbour[static_cast<std::size_t>(f)], c);
    }
    for (const auto &[cell, c] : fixed)
      a.add_diag(cell, drift * c);
    for (std::size_t i = 0; i < b.size(); ++i)
      b[i] = 1e-3 * (std::sin(0.001 * static_cast<double>(i) + 0.3 * s) +
                     0.1 * std::cos(0.37 * static_cast<double>(i)));
    if (fixed.empty()) { // closed domain (no "outlet"): a consistent, zero-mean right side
      double mean = 0.0;
      for (const double v : b)
        mean += v / static_cast<double>(b.size());
      for (auto &v : b)
        v -= mean;
    }
    const std::clock_t t0 = std::clock();
    const auto rep = solver.solve(a, b, x, "p");
    cpu += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    setup += rep.setup_seconds;
    iterate += rep.solve_seconds;
    iterations += rep.iterations;
    if (!rep.converged)
      std::printf("solve %d not converged: %s\n", s, rep.summary().c_str());
  }
  std::printf("mesh %s (%d cells) %s+%s: cpu_per_solve_s=%.4f setup_wall_s=%.4f "
              "solve_wall_s=%.4f iterations_per_solve=%.2f\n",
              path.c_str(), static_cast<int>(m.n_cells()), o.solver.c_str(),
              o.preconditioner.c_str(), cpu / solves, setup / solves, iterate / solves,
              static_cast<double>(iterations) / solves);
  return 0;
}

} // namespace

int main(int argc, char **argv) {
  par::MpiSession mpi(&argc, &argv);
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s p|u N SOLVES [key=value ...]\n", argv[0]);
    return 2;
  }
  const bool momentum = std::string(argv[1]) == "u";
  const bool on_mesh = std::string(argv[1]) == "mesh";
  const int n = on_mesh ? 0 : std::stoi(argv[2]), solves = std::stoi(argv[3]);
  std::map<std::string, std::string> kv;
  if (momentum)
    kv = {{"solver", "symgs"}, {"tolerance", "1e-5"}, {"rel_tol", "0.1"}};
  else
    kv = {{"tolerance", "1e-6"}, {"rel_tol", "0.1"}};
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    kv[a.substr(0, eq)] = a.substr(eq + 1);
  }
  const auto o = SolverOptions::from_map(kv, "bench");
  // PETSc only where the options use it, finalised before MPI (MpiSession above).
  std::unique_ptr<PetscSession> petsc;
  if (o.uses_petsc())
    petsc = std::make_unique<PetscSession>();
  if (on_mesh)
    return mesh_bench(argv[2], solves, o);
  auto id = [&](int i, int j, int k) { return static_cast<Index>(i + n * (j + n * k)); };
  std::vector<Index> owner, neighbour;
  std::vector<int> dir;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int d[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (int a = 0; a < 3; ++a) {
          if (i + d[a][0] < n && j + d[a][1] < n && k + d[a][2] < n) {
            owner.push_back(id(i, j, k));
            neighbour.push_back(id(i + d[a][0], j + d[a][1], k + d[a][2]));
            dir.push_back(a);
          }
        }
      }
  const Index cells = n * n * n;
  const auto pattern = std::make_shared<CsrPattern>(cells, owner, neighbour);
  CsrMatrix a(pattern);
  LinearSolver solver(o);
  std::vector<double> b(static_cast<std::size_t>(cells)), x(b.size(), 0.0);
  double cpu = 0.0;
  long iterations = 0;
  for (int s = 0; s < solves; ++s) {
    a.set_zero();
    const double drift = 1.0 + 0.02 * s;
    for (std::size_t f = 0; f < owner.size(); ++f) {
      // Face coefficient varying in space (stretched-cell-like contrast 1:10), drifting per solve.
      const double c = drift * (1.0 + 9.0 * std::pow(std::sin(0.01 * static_cast<double>(f)), 2));
      const double conv = momentum ? 0.5 * c * (dir[f] == 0 ? 1.0 : 0.2) : 0.0;
      a.add_face(static_cast<Index>(f), -c, -c - conv);
      a.add_diag(owner[f], c + conv);
      a.add_diag(neighbour[f], c);
    }
    for (Index i = 0; i < cells; ++i) {
      // Pressure: a fixed-value boundary along one side; momentum: relaxed diagonal (α = 0.7).
      if (momentum)
        a.add_diag(i, a.diag(i) * (1.0 / 0.7 - 1.0));
      else if (i % n == n - 1)
        a.add_diag(i, 2.0);
      b[static_cast<std::size_t>(i)] = std::sin(0.001 * i + 0.3 * s) + 0.1 * std::cos(0.37 * i);
    }
    const std::clock_t t0 = std::clock();
    const auto rep = solver.solve(a, b, x, momentum ? "U" : "p");
    cpu += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    iterations += rep.iterations;
    if (!rep.converged)
      std::printf("solve %d not converged: %s\n", s, rep.summary().c_str());
  }
  std::printf("%s n=%d^3 %s: cpu_per_solve_s=%.4f iterations_per_solve=%.2f\n", argv[1], n,
              solver.options().solver.c_str(), cpu / solves,
              static_cast<double>(iterations) / solves);
  return 0;
}
