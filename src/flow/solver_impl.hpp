#pragma once
/// Internal: the state and the algorithm steps of IncompressibleSolver (see docs/flow-methods.md
/// for the equations as implemented).
#include "vtank/flow/flow_conditions.hpp"
#include "vtank/flow/incompressible_solver.hpp"
#include "vtank/fv/fvm.hpp"
#include "vtank/fv/time_state.hpp"
#include "vtank/linalg/anderson_acceleration.hpp"
#include "vtank/linalg/csr_matrix.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <array>
#include <memory>
#include <vector>

namespace vtank::flow {

struct IncompressibleSolver::Impl {
  Impl(const fv::FvMesh &mesh, double nu, std::vector<FlowBoundary> boundaries,
       SolverSettings settings);

  const fv::FvMesh *fv;
  double nu;
  std::vector<FlowBoundary> boundaries;
  SolverSettings settings;
  fv::TimeState time;
  int iteration = 0; ///< steady: SIMPLE iterations done
  bool steady;
  bool orthogonal = true; ///< no non-orthogonal correction anywhere (skips its gradients)
  std::array<bool, 3> solve_component{true, true, true}; ///< false: empty direction (2-D)
  bool skewed = false; ///< some face centre is off the line between its cells
  /// x_f − x_f' per coupled face (index i into coupled_faces()), x_f' where the line PN crosses
  /// the face [m]: recomputed from the geometry at each access (skew[i]), not stored.
  struct SkewVectors {
    const fv::FvMesh *fv;
    Vec3 operator[](std::size_t i) const;
  } skew{fv};

  // Fields and fluxes.
  fv::FaceScalars flux, flux_prev;
  fv::FaceScalars flux_old, flux_old_old; ///< old-time fluxes: transient only (steady: empty)
  fv::VectorField u;
  fv::ScalarField p;
  std::vector<detail::FaceFluxKind> face_kind; ///< boundary faces (index f − n_internal)

  // Schemes and solvers.
  std::unique_ptr<fv::ConvectionScheme> convection;
  fv::GradientScheme gradient;
  fv::LaplacianScheme laplacian;
  linalg::LinearSolver u_solver, p_solver;
  /// Momentum matrix (also holds the assembled equation's off-diagonals, see momentum()).
  linalg::CsrMatrix u_matrix;
  /// Pressure matrix: its own storage in transient runs (PISO correctors need H of the kept
  /// momentum equation); steady runs assemble it into u_matrix's storage, whose momentum values
  /// are dead once predict_flux has formed H (8 B per matrix entry less), unless a linear
  /// solver is PETSc's (its Mat wraps the CsrMatrix arrays: one per matrix).
  std::unique_ptr<linalg::CsrMatrix> p_matrix_store;
  linalg::CsrMatrix &p_matrix;

  // Pressure reference (closed domains).
  bool p_fixed_level = false;    ///< some boundary face fixes p
  bool p_matrix_current = false; ///< p_matrix matches the current (V/A)_f
  Index ref_cell = -1;           ///< local cell holding the reference on its rank (or -1)

  // Work arrays (sized once; predict_flux's face values are temporaries of that step).
  std::vector<Vec3> u_prev;     ///< velocity at the start of the outer iteration
  std::vector<double> a_diag;   ///< A_P of the momentum matrix (relaxed, with ddt) [m³/s]
  std::vector<double> a_core;   ///< A_P without the time term (relaxed) [m³/s]
  std::vector<double> rau;      ///< V/A_P (SIMPLEC: V/(A − ΣH) after predict_flux), cells incl.
                                ///< halos [s]
  std::vector<double> rau_face; ///< (V/A)_f on all faces [s]
  std::vector<Vec3> hbya;       ///< H/A, cells incl. halos [m/s]
  /// Right side of the pressure equation without the non-orthogonal part: pressure-face sources
  /// (and the reference-cell term) − Σ_f F*_f per cell [m³/s].
  std::vector<double> rhs_base;
  std::vector<double> b_work, x_work; ///< linear-solver right side and unknowns
  std::vector<Vec3> grad_p;           ///< ∇p, cells incl. halos
  /// p (cells incl. halos, then boundary faces) of which grad_p is the gradient, kept from the
  /// end of a corrector to the next momentum predictor, which then reuses grad_p if p is
  /// bit-for-bit the same (else, e.g. after a boundary update, it recomputes it).
  std::vector<double> grad_p_source;
  double alpha_u_used = 1.0; ///< relaxation of the current outer iteration

  [[nodiscard]] bool shares_matrix_storage() const {
    return steady && !settings.momentum_solver.uses_petsc() &&
           !settings.pressure_solver.uses_petsc();
  }

  // Steps.
  void keep_grad_p_source();
  [[nodiscard]] bool grad_p_current() const;
  void update_face_kinds();
  void find_reference_cell();
  /// Momentum predictor with relaxation alpha; returns max initial residual and iterations.
  std::pair<double, int> momentum(double alpha, bool solve);
  /// One pressure corrector (with its non-orthogonal correctors); returns the first initial
  /// residual and the iterations. `relax_p` < 1 relaxes the pressure (SIMPLE).
  /// u_boundaries false: u's boundary values are left to the caller (an accelerated SIMPLE
  /// iteration sets u again from the mixed state, and refreshes them then).
  std::pair<double, int> pressure_corrector(double relax_p, bool simplec, bool u_boundaries = true);
  /// H/A and V/A per cell, the predicted face flux F* (internal, processor and pressure faces)
  /// and (V/A)_f of the pressure equation; SIMPLEC uses V/(A − ΣH).
  void predict_flux(bool simplec);
  /// SIMPLEC: F* += (r̃_f − r_f)(∇p)_f·S and (V/A)_f ← r̃_f (see predict_flux).
  void simplec_face_shift();
  /// Σ|Σ_f F_f| / ΣV over the owned cells [1/s]; and the maximum Courant number. Both use
  /// b_work as scratch (free between the linear solves).
  [[nodiscard]] double continuity_error();
  [[nodiscard]] double courant_number();
  StepReport simple_iteration();

  // Steady acceleration (settings.anderson_depth > 0; steady_acceleration.cpp).
  std::unique_ptr<linalg::AndersonAcceleration> anderson;
  std::vector<double> state_x, state_g, state_w; ///< (u, p, F) packed: x_k, G(x_k), weights
  /// Packs the active u components and p of the owned cells and F of the faces of
  /// for_each_state_face_range (not the empty patches') into `out`.
  void pack_state(std::vector<double> &out) const;
  /// The inverse of pack_state (then refreshes halos and boundary values of u and p).
  void unpack_state(const std::vector<double> &in);
  /// Norm weights of the packed state: V_c/ΣV for u, V_c/(U² ΣV) for p and (n·d)_f/(|S_f| ΣV)
  /// for F (F/|S| a velocity over the volume |S|(n·d)), halved on processor faces (each rank
  /// holds them); U the largest |u| of the current field.
  void set_state_weights();
  /// range(begin, end, share) over the faces of the state: internal faces, then every non-empty
  /// patch (share 0.5 on processor patches, whose faces both ranks hold; else 1).
  template <class F> void for_each_state_face_range(F &&range) const;
  /// x_{k+1} from x_k (state_x) and G(x_k) (the current fields).
  void accelerate();
  StepReport transient_step();

  // The assembled momentum equation (kept between the predictor and the correctors).
  fv::FvMatrix<Vec3> *u_eqn = nullptr;
  std::unique_ptr<fv::FvMatrix<Vec3>> u_eqn_store;
};

} // namespace vtank::flow
