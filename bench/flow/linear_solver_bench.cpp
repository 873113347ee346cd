// Linear-solver micro-benchmark on SIMPLE-like systems (never a test): a sequence of pressure-like
// (7-point Laplacian, varying coefficients, slowly drifting) or momentum-like (Laplacian + upwind
// convection + relaxed diagonal) matrices on an n³ grid, solved to SIMPLE's stopping rule.
//   linear_solver_bench p|u N SOLVES [solver.key=value ...] [components=3]
//   linear_solver_bench mesh POLYMESH_CASE SOLVES [solver.key=value ...]
//   linear_solver_bench file SYSTEM SOLVES [solver.key=value ...] [components=1]
// "file": a momentum system written by a run with VTANK_LINALG_DUMP=SYSTEM:N (the N-th
// solve_components call, linalg/system_dump.hpp; e.g. the cavity's U at SIMPLE iteration N),
// solved SOLVES times from its dumped initial guess by solve_components (components=1: three
// separate solve() calls with each diagonal written into the matrix, as before solve_components);
// defaults U's stopping rule of the bench cases (tolerance 1e-8, rel_tol 0.1).
// "mesh": the pressure Laplacian of an OpenFOAM mesh (e.g. the pitzDaily 3-D case that
// flow_vs_openfoam.sh / foam_cases.sh build): face coefficients |S_f|²/(d·S_f) scaled by a
// drifting 1:10 factor per solve (like SIMPLEC's 1/(a_P − H1) weights), fixed value on the patch
// "outlet" (none: a closed domain, right side made zero-mean), zero gradient elsewhere; under
// mpirun the mesh is partitioned by METIS (same systems on every rank count). Prints CPU
// seconds per solve (set-up included), the wall seconds of set-up and iterations per solve
// (SolveReport), and iterations per solve. PETSC_OPTIONS="-vtank_..." tunes the preconditioner
// (e.g. -vtank_pc_hypre_boomeramg_relax_type_all symmetric-SOR/Jacobi).
#include "vtank/linalg/linear_solver.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/linalg/system_dump.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/mesh/partition.hpp"
#include "vtank/par/communicator.hpp"

#include <array>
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
/// On several ranks the mesh is partitioned (METIS) and the matrix distributed; coefficients and
/// right side depend on global cell ids only, so every rank count solves the same systems.
int mesh_bench(const std::string &path, int solves, const SolverOptions &o) {
  const auto comm = par::Communicator::world();
  const mesh::PolyMesh m = mesh::distribute(mesh::read_foam_mesh(path), comm);
  const Index nc = m.n_cells(), nf = m.n_internal_faces();
  std::vector<Index> owner, neighbour;
  std::vector<double> coeff, weight;
  auto face_coeff = [&](Index f, Index own, Index nbr) {
    const auto d = m.cell_centre(nbr) - m.cell_centre(own);
    owner.push_back(own);
    neighbour.push_back(nbr);
    coeff.push_back(m.face_area(f).squaredNorm() / d.dot(m.face_area(f)));
    const auto g = static_cast<double>(m.global_cell(own) + m.global_cell(nbr));
    weight.push_back(1.0 + 9.0 * std::pow(std::sin(0.005 * g), 2));
  };
  for (Index f = 0; f < nf; ++f)
    face_coeff(f, m.owner(f), m.neighbour(f));
  for (Index f = nf; f < m.n_faces(); ++f) // processor faces: couplings to halo cells
    if (m.halo_cell(f) >= 0)
      face_coeff(f, m.owner(f), m.halo_cell(f));
  const Index out = m.find_patch("outlet");
  std::vector<std::pair<Index, double>> fixed;
  if (out >= 0) {
    const auto &pt = m.patches()[static_cast<std::size_t>(out)];
    for (Index f = pt.start; f < pt.end(); ++f)
      fixed.emplace_back(m.owner(f), m.face_area_magnitude(f) /
                                         (m.face_centre(f) - m.cell_centre(m.owner(f))).norm());
  }
  const bool any_fixed = comm.sum(static_cast<double>(fixed.size())) > 0.0;
  // Global rows: contiguous per rank in rank order; halo rows from their owners.
  linalg::RowLayout layout;
  layout.comm = comm.mpi_comm();
  const std::int64_t mine = nc;
  const auto counts = comm.allgatherv(std::span<const std::int64_t>(&mine, 1));
  for (int r = 0; r < comm.rank(); ++r)
    layout.row_start += counts[static_cast<std::size_t>(r)];
  layout.n_global = comm.sum(mine);
  std::vector<double> rows(static_cast<std::size_t>(m.n_total_cells()), -1.0);
  for (Index c = 0; c < nc; ++c)
    rows[static_cast<std::size_t>(c)] = static_cast<double>(layout.row_start + c);
  m.halo().exchange(rows);
  for (auto c = static_cast<std::size_t>(nc); c < rows.size(); ++c)
    layout.halo_global.push_back(static_cast<std::int64_t>(rows[c]));
  const auto pattern = std::make_shared<CsrPattern>(nc, owner, neighbour, std::move(layout));
  CsrMatrix a(pattern);
  LinearSolver solver(o);
  std::vector<double> b(static_cast<std::size_t>(nc)), x(b.size(), 0.0);
  double cpu = 0.0, setup = 0.0, iterate = 0.0;
  long iterations = 0;
  for (int s = 0; s < solves; ++s) {
    a.set_zero();
    const double drift = 1.0 + 0.02 * s;
    for (std::size_t f = 0; f < owner.size(); ++f) {
      const double c = drift * weight[f] * coeff[f];
      a.add_face(static_cast<Index>(f), -c, -c);
      a.add_diag(owner[f], c);
      if (neighbour[f] < nc)
        a.add_diag(neighbour[f], c);
    }
    for (const auto &[cell, c] : fixed)
      a.add_diag(cell, drift * c);
    double mean = 0.0;
    for (Index i = 0; i < nc; ++i) {
      const auto g = static_cast<double>(m.global_cell(i));
      b[static_cast<std::size_t>(i)] =
          1e-3 * (std::sin(0.001 * g + 0.3 * s) + 0.1 * std::cos(0.37 * g));
      mean += b[static_cast<std::size_t>(i)];
    }
    if (!any_fixed) { // closed domain (no "outlet"): a consistent, zero-mean right side
      mean = comm.sum(mean) / static_cast<double>(pattern->n_global_rows());
      for (auto &v : b)
        v -= mean;
    }
    const std::clock_t t0 = std::clock();
    const auto rep = solver.solve(a, b, x, "p");
    cpu += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    setup += rep.setup_seconds;
    iterate += rep.solve_seconds;
    iterations += rep.iterations;
    if (!rep.converged && comm.is_root())
      std::printf("solve %d not converged: %s\n", s, rep.summary().c_str());
  }
  double xsum = 0.0;
  for (const double v : x)
    xsum += std::abs(v);
  const double total_cpu = comm.sum(cpu), sum_abs_x = comm.sum(xsum);
  if (comm.is_root())
    std::printf("mesh %s (%lld cells, %d ranks) %s+%s: cpu_per_solve_s=%.4f (all ranks %.4f) "
                "setup_wall_s=%.4f solve_wall_s=%.4f iterations_per_solve=%.2f sum|x|=%.10e\n",
                path.c_str(), static_cast<long long>(pattern->n_global_rows()), comm.size(),
                o.solver.c_str(), o.preconditioner.c_str(), cpu / solves, total_cpu / solves,
                setup / solves, iterate / solves, static_cast<double>(iterations) / solves,
                sum_abs_x);
  return 0;
}

/// A dumped momentum system (see the file comment), solved SOLVES times.
int file_bench(const std::string &path, int solves, const SolverOptions &o, bool separate) {
  const DumpedSystem sys = read_system(path);
  const auto n = static_cast<std::size_t>(sys.pattern->n_rows());
  CsrMatrix a = *sys.a;
  LinearSolver solver(o);
  const std::array<bool, 3> active = sys.active;
  double cpu = 0.0, sum_x = 0.0;
  long iterations = 0;
  std::vector<double> bk(n), xk(n);
  for (int s = 0; s < solves; ++s) {
    std::vector<double> x = sys.x;
    std::array<SolveReport, 3> reps;
    const std::clock_t t0 = std::clock();
    if (!separate) {
      a.mark_modified(); // a new matrix every solve, as in a SIMPLE iteration
      reps = solver.solve_components(a, sys.diag, sys.b, x, active, "U");
    } else {
      for (std::size_t k = 0; k < 3; ++k) {
        if (!active[k])
          continue;
        auto vals = a.values();
        for (std::size_t i = 0; i < n; ++i) {
          vals[static_cast<std::size_t>(a.pattern().diag_pos(static_cast<Index>(i)))] =
              sys.diag[3 * i + k];
          bk[i] = sys.b[3 * i + k];
          xk[i] = x[3 * i + k];
        }
        reps[k] = solver.solve(a, bk, xk, std::string("U") + "xyz"[k]);
        for (std::size_t i = 0; i < n; ++i)
          x[3 * i + k] = xk[i];
      }
    }
    cpu += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    for (std::size_t k = 0; k < 3; ++k) {
      if (!active[k])
        continue;
      iterations += reps[k].iterations;
      if (!reps[k].converged)
        std::printf("solve %d not converged: %s\n", s, reps[k].summary().c_str());
      if (s == 0)
        std::printf("  %s\n", reps[k].summary().c_str());
    }
    sum_x = 0.0;
    for (const double v : x)
      sum_x += std::abs(v);
  }
  std::printf("file %s (%zu cells) %s+%s%s: cpu_per_solve_s=%.6f iterations_per_solve=%.2f "
              "(all components) sum|x|=%.10e\n",
              path.c_str(), n, o.solver.c_str(), o.preconditioner.c_str(),
              separate ? " (components=1)" : "", cpu / solves,
              static_cast<double>(iterations) / solves, sum_x);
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
  const bool on_file = std::string(argv[1]) == "file";
  const int n = on_mesh || on_file ? 0 : std::stoi(argv[2]), solves = std::stoi(argv[3]);
  std::map<std::string, std::string> kv;
  if (on_file)
    kv = {{"solver", "bicgstab"},
          {"preconditioner", "dilu"},
          {"tolerance", "1e-8"},
          {"rel_tol", "0.1"}};
  else if (momentum)
    kv = {{"solver", "symgs"}, {"tolerance", "1e-5"}, {"rel_tol", "0.1"}};
  else
    kv = {{"tolerance", "1e-6"}, {"rel_tol", "0.1"}};
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    kv[a.substr(0, eq)] = a.substr(eq + 1);
  }
  // components=3 (u only): the three velocity components of one matrix by
  // LinearSolver::solve_components (one matrix pass per sweep) instead of three solves.
  const bool components = kv.count("components") > 0 && kv["components"] == "3";
  const bool separate = kv.count("components") > 0 && kv["components"] == "1";
  kv.erase("components");
  const auto o = SolverOptions::from_map(kv, "bench");
  // PETSc only where the options use it, finalised before MPI (MpiSession above).
  std::unique_ptr<PetscSession> petsc;
  if (o.uses_petsc())
    petsc = std::make_unique<PetscSession>();
  if (on_mesh)
    return mesh_bench(argv[2], solves, o);
  if (on_file)
    return file_bench(argv[2], solves, o, separate);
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
  std::vector<double> diag3(3 * b.size()), b3(diag3.size()), x3(diag3.size(), 0.0);
  std::vector<double> bk(b.size()), xk[3] = {x, x, x};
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
    if (momentum) {
      // Three components: right sides b·(1, 0.5, −0.3) + k, the same matrix.
      for (std::size_t i = 0; i < b.size(); ++i)
        for (std::size_t k = 0; k < 3; ++k) {
          diag3[3 * i + k] = a.diag(static_cast<Index>(i));
          b3[3 * i + k] = b[i] * (k == 0 ? 1.0 : k == 1 ? 0.5 : -0.3) + static_cast<double>(k);
        }
      const std::clock_t t0 = std::clock();
      std::array<SolveReport, 3> reps;
      if (components) {
        reps = solver.solve_components(a, diag3, b3, x3, {true, true, true}, "U");
      } else {
        for (std::size_t k = 0; k < 3; ++k) {
          for (std::size_t i = 0; i < b.size(); ++i)
            bk[i] = b3[3 * i + k];
          reps[k] = solver.solve(a, bk, xk[k], std::string("U") + "xyz"[k]);
        }
      }
      cpu += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
      for (const auto &rep : reps) {
        iterations += rep.iterations;
        if (!rep.converged)
          std::printf("solve %d not converged: %s\n", s, rep.summary().c_str());
      }
      continue;
    }
    const std::clock_t t0 = std::clock();
    const auto rep = solver.solve(a, b, x, "p");
    cpu += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    iterations += rep.iterations;
    if (!rep.converged)
      std::printf("solve %d not converged: %s\n", s, rep.summary().c_str());
  }
  std::printf("%s n=%d^3 %s%s: cpu_per_solve_s=%.4f iterations_per_solve=%.2f%s\n", argv[1], n,
              solver.options().solver.c_str(), components ? " (components=3)" : "", cpu / solves,
              static_cast<double>(iterations) / solves,
              momentum ? " (U: per solve of all three components)" : "");
  return 0;
}
