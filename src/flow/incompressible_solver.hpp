#pragma once
/// Laminar incompressible Navier–Stokes on a collocated unstructured grid (spec/flow-solver.md):
///   ∂u/∂t + ∇·(u u) = −∇p + ∇·(ν ∇u),  ∇·u = 0,   p kinematic [m²/s²].
/// Steady: SIMPLE or SIMPLEC with under-relaxation. Transient: PISO (one outer iteration) or PIMPLE
/// (outer iterations with residual control), implicit Euler or BDF2, optional adaptive Δt from a
/// Courant limit. Face fluxes by Rhie–Chow interpolation made consistent with under-relaxation
/// and the time term, so converged steady solutions do not depend on the relaxation factors and
/// transient ones do not depend on Δt through the pressure smoothing.
///
/// THIS HEADER IS THE CONTRACT between the solver, its tests and the `vtank cfd` case runner.
#include "vtank/flow/flow_boundary.hpp"
#include "vtank/fv/vol_field.hpp"
#include "vtank/linalg/solver_options.hpp"

#include <memory>
#include <string>
#include <vector>

namespace vtank::flow {

enum class Algorithm { simple, simplec, piso, pimple };

/// Numerical settings (defaults as users of OpenFOAM would expect for laminar cases).
struct SolverSettings {
  Algorithm algorithm = Algorithm::simple;
  std::string time_scheme = "bdf2"; ///< transient: "euler" | "bdf2" (ignored when steady)
  double dt = 1e-3;                 ///< initial/fixed time step [s]
  double max_courant = 0.0;         ///< > 0: adapt Δt so that max Co ≤ this after each step
  double max_dt = 1e300;            ///< upper bound of the adapted Δt [s]
  int n_outer = 1;                  ///< PIMPLE: maximum outer iterations per step (PISO: 1)
  int n_correctors = 2;             ///< PISO/PIMPLE pressure correctors per outer iteration
  int n_nonorth_correctors = 0;     ///< extra pressure solves for the non-orthogonal correction
  double outer_tolerance = 1e-4;    ///< PIMPLE: stop outer iterations below this initial residual
  double relax_u = 0.7;             ///< SIMPLE momentum relaxation (PIMPLE: on all but last outer)
  double relax_p = 0.3;             ///< SIMPLE pressure relaxation (SIMPLEC: 1 is fine)
  std::string convection = "linear_upwind"; ///< fv convection scheme name (deferred correction)
  /// fv gradient scheme name, or "auto": gauss_skew_corrected where some face centre is off the
  /// line between its cells (plain Gauss is O(1) wrong there), gauss_linear otherwise.
  std::string gradient = "gauss_linear";
  std::string laplacian = "corrected"; ///< fv laplacian scheme name
  linalg::SolverOptions momentum_solver = linalg::SolverOptions::asymmetric_default();
  linalg::SolverOptions pressure_solver = linalg::SolverOptions::symmetric_default();
  /// Closed domains (no pressure-fixing patch): p = reference_pressure at the cell nearest to
  /// reference_point [m], kinematic [m²/s²].
  Vec3 reference_point = Vec3::Zero();
  double reference_pressure = 0.0;
  /// Rhie–Chow flux consistent with under-relaxation and the time term (docs/flow-methods.md);
  /// false gives the plain H/A interpolation (results then depend on α_u and Δt; for tests).
  bool consistent_rhie_chow = true;
  /// Skewness correction of the interpolated H/A on faces whose centre is off the line between
  /// the cell centres (docs/flow-methods.md §2).
  bool skewness_correction = true;
  /// SIMPLEC: lower bound of A − Σ_N a_N as a fraction of A in r̃ = V/(A − Σ_N a_N) (cells where
  /// outflow through fixed-value faces makes it small). With a deferred-correction (upwind)
  /// momentum matrix A − Σ_N a_N ≈ (1 − α_u) A, so for α_u > 1 − simplec_floor the bound holds
  /// everywhere and over-corrects p by simplec_floor/(1 − α_u): 0.05 at α_u 0.98 (2.5×) makes the
  /// cavity diverge, 0.033 (1.67×, as 0.05 at 0.97) converges in fewer iterations than 0.97
  /// (docs/flow-performance.md, fifth round). The converged solution does not depend on it.
  double simplec_floor = 0.05;
  /// Steady: Anderson acceleration of the SIMPLE(C) iteration on the state (u, p, F), keeping
  /// this many difference columns (0: off, plain SIMPLE(C)); see docs/flow-methods.md. It
  /// changes the path, not the converged solution.
  int anderson_depth = 0;
  /// Steady: damping β of the accelerated step x + β f − (ΔX + β ΔF) γ, in (0, 1].
  double anderson_damping = 1.0;
  /// Steady: the first SIMPLE iteration that is accelerated (the ones before are plain).
  int anderson_start = 1;
};

/// Normalised initial residuals of one step / iteration (OpenFOAM-style, see SolverOptions) and
/// the continuity error Σ|∇·u| V / Σ V · (L/U scaling left to the caller).
struct StepReport {
  double time = 0.0, dt = 0.0;
  int outer_iterations = 0;
  double residual_u = 0.0; ///< max over components of the momentum initial residuals (-)
  double residual_p = 0.0; ///< first pressure solve's initial residual of the step (-)
  double continuity = 0.0; ///< volume-weighted mean |Σ_f F_f| / V after the step [1/s]
  double max_courant = 0.0;
  int linear_iterations_u = 0, linear_iterations_p = 0;
};

class IncompressibleSolver {
public:
  /// Every non-empty, non-processor patch of the mesh needs exactly one FlowBoundary
  /// (InputError naming the patch otherwise). nu: kinematic viscosity [m²/s] (> 0).
  IncompressibleSolver(const fv::FvMesh &mesh, double nu, std::vector<FlowBoundary> boundaries,
                       SolverSettings settings);
  ~IncompressibleSolver();
  IncompressibleSolver(IncompressibleSolver &&) noexcept;
  IncompressibleSolver &operator=(IncompressibleSolver &&) noexcept;

  /// Fields: set the initial condition through these before the first advance(), then call
  /// initialise_fluxes() (face fluxes from the initial u).
  [[nodiscard]] fv::VectorField &velocity();
  [[nodiscard]] fv::ScalarField &pressure();
  [[nodiscard]] const fv::VectorField &velocity() const;
  [[nodiscard]] const fv::ScalarField &pressure() const;
  /// Volume flux through every face (internal then boundary), out of the owner [m³/s].
  [[nodiscard]] const fv::FaceScalars &flux() const;
  void initialise_fluxes();

  /// Steady: one SIMPLE(C) iteration. Transient: one time step (t ← t + Δt).
  StepReport advance();
  /// Steady only: iterate until residual_u and residual_p < tolerance or max_iterations;
  /// returns the last report.
  StepReport run_steady(double tolerance, int max_iterations);
  [[nodiscard]] bool is_steady() const;
  [[nodiscard]] double time() const;
  [[nodiscard]] double dt() const;
  [[nodiscard]] int step() const;
  [[nodiscard]] double nu() const;
  [[nodiscard]] const SolverSettings &settings() const;
  [[nodiscard]] const fv::FvMesh &fv_mesh() const;

  /// Checkpoint/restart (flow/restart/solver_checkpoint.hpp) reads and restores the state.
  friend struct SolverStateAccess;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace vtank::flow
