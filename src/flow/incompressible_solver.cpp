#include "vtank/flow/incompressible_solver.hpp"

#include "vtank/core/error.hpp"
#include "vtank/flow/solver_impl.hpp"

#include <algorithm>
#include <cmath>

namespace vtank::flow {
namespace {

std::size_t uz(Index i) { return static_cast<std::size_t>(i); }

bool is_steady_algorithm(Algorithm a) { return a == Algorithm::simple || a == Algorithm::simplec; }

SolverSettings checked(SolverSettings s) {
  const auto fail = [](const std::string &key, const std::string &msg) {
    throw InputError(SourceLocation{"", 0, "solver." + key}, msg);
  };
  if (!(s.dt > 0.0))
    fail("dt", "time step must be > 0");
  if (s.max_courant < 0.0)
    fail("max_courant", "Courant limit must be >= 0");
  if (!(s.max_dt > 0.0))
    fail("max_dt", "maximum time step must be > 0");
  if (s.n_outer < 1)
    fail("n_outer", "at least one outer iteration");
  if (s.n_correctors < 1)
    fail("n_correctors", "at least one pressure corrector");
  if (s.n_nonorth_correctors < 0)
    fail("n_nonorth_correctors", "must be >= 0");
  if (!(s.relax_u > 0.0 && s.relax_u <= 1.0))
    fail("relax_u", "velocity relaxation must be in (0, 1]");
  if (!(s.relax_p > 0.0 && s.relax_p <= 1.0))
    fail("relax_p", "pressure relaxation must be in (0, 1]");
  if (!(s.simplec_floor > 0.0 && s.simplec_floor <= 1.0))
    fail("simplec_floor", "SIMPLEC bound must be in (0, 1]");
  if (s.anderson_depth < 0)
    fail("anderson_depth", "must be >= 0 (0: no acceleration)");
  if (!(s.anderson_damping > 0.0 && s.anderson_damping <= 1.0))
    fail("anderson_damping", "must be in (0, 1]");
  if (s.anderson_start < 1)
    fail("anderson_start", "must be >= 1");
  if (s.time_scheme != "euler" && s.time_scheme != "bdf2")
    fail("time_scheme", "unknown time scheme '" + s.time_scheme + "' (valid: euler, bdf2)");
  if (s.algorithm == Algorithm::piso)
    s.n_outer = 1;
  s.momentum_solver.validate("solver.momentum_solver");
  s.pressure_solver.validate("solver.pressure_solver");
  return s;
}

double checked_nu(double nu) {
  if (!(nu > 0.0) || !std::isfinite(nu)) {
    throw InputError(SourceLocation{"", 0, "fluid.nu"},
                     "kinematic viscosity must be > 0, got " + std::to_string(nu));
  }
  return nu;
}

/// "auto" starts as plain Gauss; the constructor switches skewed meshes to the corrected form.
std::string plain_if_auto(const std::string &gradient) {
  return gradient == "auto" ? "gauss_linear" : gradient;
}

} // namespace

IncompressibleSolver::Impl::Impl(const fv::FvMesh &mesh, double nu_in,
                                 std::vector<FlowBoundary> bcs, SolverSettings s)
    : fv(&mesh), nu(checked_nu(nu_in)), boundaries(std::move(bcs)), settings(checked(std::move(s))),
      time(0.0, settings.dt,
           is_steady_algorithm(settings.algorithm) ? "steady" : settings.time_scheme),
      steady(is_steady_algorithm(settings.algorithm)), flux(uz(mesh.mesh().n_faces()), 0.0),
      flux_prev(steady ? fv::FaceScalars() : flux), flux_old(steady ? fv::FaceScalars() : flux),
      flux_old_old(flux_old), u(mesh, "U"), p(mesh, "p"),
      convection(fv::make_convection_scheme(settings.convection)),
      gradient(fv::GradientScheme::parse(plain_if_auto(settings.gradient))),
      laplacian(fv::LaplacianScheme::parse(settings.laplacian, plain_if_auto(settings.gradient))),
      u_solver(settings.momentum_solver), p_solver(settings.pressure_solver),
      u_matrix(mesh.pattern()),
      p_matrix_store(shares_matrix_storage() ? nullptr
                                             : std::make_unique<linalg::CsrMatrix>(mesh.pattern())),
      p_matrix(p_matrix_store ? *p_matrix_store : u_matrix) {
  detail::set_flow_conditions(mesh, boundaries, flux, u, p);
  const auto &m = mesh.mesh();
  double max_k = 0.0;
  for (Index f = 0; f < m.n_faces(); ++f)
    max_k = std::max(max_k, mesh.correction(f).norm() / m.face_area_magnitude(f));
  orthogonal = mesh.global_sum(max_k > 1e-10 ? 1.0 : 0.0) == 0.0;
  if (orthogonal)
    laplacian.correction = fv::LaplacianScheme::Correction::uncorrected;
  // 2-D meshes: a direction normal to every empty face (and there are some) is not solved.
  for (int k = 0; k < 3; ++k) {
    double n_empty = 0.0, n_off = 0.0;
    for (Index pi = 0; pi < static_cast<Index>(m.patches().size()); ++pi) {
      if (!mesh.is_empty_patch(pi))
        continue;
      const auto &patch = m.patches()[uz(pi)];
      for (Index f = patch.start; f < patch.end(); ++f) {
        n_empty += 1.0;
        n_off += std::abs(std::abs(mesh.normal(f)[k]) - 1.0) > 1e-12 ? 1.0 : 0.0;
      }
    }
    solve_component[uz(k)] = !(mesh.global_sum(n_empty) > 0.0 && mesh.global_sum(n_off) == 0.0);
  }
  const auto faces = mesh.coupled_faces();
  double max_skew = 0.0;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Index f = faces[i];
    const Vec3 d = m.cell_centre(mesh.nbr(f)) - m.cell_centre(m.owner(f));
    max_skew = std::max(max_skew, skew[i].norm() / d.norm());
  }
  const bool mesh_skewed = mesh.global_sum(max_skew > 1e-8 ? 1.0 : 0.0) > 0.0;
  skewed = settings.skewness_correction && mesh_skewed;
  if (settings.gradient == "auto" && mesh_skewed) {
    gradient = fv::GradientScheme::parse("gauss_skew_corrected");
    laplacian.gradient = gradient;
  }
  face_kind.assign(uz(m.n_boundary_faces()), detail::FaceFluxKind::none);
  rhs_base.assign(uz(m.n_cells()), 0.0);
  b_work.assign(uz(m.n_cells()), 0.0);
  x_work.assign(uz(m.n_cells()), 0.0);
  find_reference_cell();
}

Vec3 IncompressibleSolver::Impl::SkewVectors::operator[](std::size_t i) const {
  return fv->skew(fv->coupled_faces()[i]);
}

void IncompressibleSolver::Impl::find_reference_cell() {
  const auto &m = fv->mesh();
  double best = 1e300;
  Index cell = -1;
  for (Index c = 0; c < m.n_cells(); ++c) {
    const double d = (m.cell_centre(c) - settings.reference_point).squaredNorm();
    if (d < best) {
      best = d;
      cell = c;
    }
  }
  const auto &comm = m.halo().comm();
  const double global_best = comm.min(best);
  // Lowest rank among the ties holds the reference.
  const double my_rank = best == global_best ? static_cast<double>(comm.rank()) : 1e300;
  const double holder = comm.min(my_rank);
  ref_cell = static_cast<double>(comm.rank()) == holder ? cell : -1;
}

IncompressibleSolver::IncompressibleSolver(const fv::FvMesh &mesh, double nu,
                                           std::vector<FlowBoundary> boundaries,
                                           SolverSettings settings)
    : impl_(std::make_unique<Impl>(mesh, nu, std::move(boundaries), std::move(settings))) {}
IncompressibleSolver::~IncompressibleSolver() = default;
IncompressibleSolver::IncompressibleSolver(IncompressibleSolver &&) noexcept = default;
IncompressibleSolver &IncompressibleSolver::operator=(IncompressibleSolver &&) noexcept = default;

fv::VectorField &IncompressibleSolver::velocity() { return impl_->u; }
fv::ScalarField &IncompressibleSolver::pressure() { return impl_->p; }
const fv::VectorField &IncompressibleSolver::velocity() const { return impl_->u; }
const fv::ScalarField &IncompressibleSolver::pressure() const { return impl_->p; }
const fv::FaceScalars &IncompressibleSolver::flux() const { return impl_->flux; }
bool IncompressibleSolver::is_steady() const { return impl_->steady; }
double IncompressibleSolver::time() const {
  return impl_->steady ? static_cast<double>(impl_->iteration) : impl_->time.time();
}
double IncompressibleSolver::dt() const { return impl_->time.dt(); }
int IncompressibleSolver::step() const {
  return impl_->steady ? impl_->iteration : impl_->time.step();
}
double IncompressibleSolver::nu() const { return impl_->nu; }
const SolverSettings &IncompressibleSolver::settings() const { return impl_->settings; }
const fv::FvMesh &IncompressibleSolver::fv_mesh() const { return *impl_->fv; }

void IncompressibleSolver::initialise_fluxes() {
  auto &s = *impl_;
  const auto &m = s.fv->mesh();
  const double t = s.time.time();
  s.u.correct_boundary_conditions(t);
  const auto of = detail::boundary_of_patch(*s.fv, s.boundaries);
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    const double w = s.fv->weight(f);
    const Vec3 uf = w * s.u[m.owner(f)] + (1.0 - w) * s.u[m.neighbour(f)];
    s.flux[uz(f)] = uf.dot(m.face_area(f));
  }
  for (Index p = 0; p < static_cast<Index>(m.patches().size()); ++p) {
    const auto &patch = m.patches()[uz(p)];
    const bool coupled = s.fv->is_coupled_patch(p);
    for (Index f = patch.start; f < patch.end(); ++f) {
      if (s.fv->is_empty_patch(p)) {
        s.flux[uz(f)] = 0.0;
      } else if (coupled) {
        const double w = s.fv->weight(f);
        const Vec3 uf = w * s.u[m.owner(f)] + (1.0 - w) * s.u[s.fv->nbr(f)];
        s.flux[uz(f)] = uf.dot(m.face_area(f));
      } else if (const int b = of[uz(p)];
                 b >= 0 && s.boundaries[uz(b)].type == FlowBoundaryType::far_field) {
        // Far field: start from u∞ so that the inflow/outflow split follows u∞·n.
        s.flux[uz(f)] = s.boundaries[uz(b)].velocity(m.face_centre(f), t).dot(m.face_area(f));
      } else {
        s.flux[uz(f)] = s.u.boundary_value(f).dot(m.face_area(f));
      }
    }
  }
  s.update_face_kinds();
  for (Index f = m.n_internal_faces(); f < m.n_faces(); ++f) {
    if (s.face_kind[uz(f - m.n_internal_faces())] == detail::FaceFluxKind::none)
      s.flux[uz(f)] = 0.0;
  }
  s.u.correct_boundary_conditions(t);
  s.p.correct_boundary_conditions(t);
  if (!s.steady) { // previous and old-time fluxes: transient runs only (steady keeps them empty)
    s.flux_prev = s.flux;
    s.flux_old = s.flux;
    s.flux_old_old = s.flux;
  }
}

StepReport IncompressibleSolver::advance() {
  return impl_->steady ? impl_->simple_iteration() : impl_->transient_step();
}

StepReport IncompressibleSolver::run_steady(double tolerance, int max_iterations) {
  if (!impl_->steady)
    throw InputError(SourceLocation{"", 0, "solver.algorithm"},
                     "run_steady needs a steady algorithm (simple, simplec)");
  StepReport r;
  for (int i = 0; i < max_iterations; ++i) {
    r = advance();
    if (r.residual_u < tolerance && r.residual_p < tolerance)
      break;
  }
  return r;
}

} // namespace vtank::flow
