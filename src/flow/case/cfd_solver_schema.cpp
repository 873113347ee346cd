// Declared grammar of the [solver], [initial], [output] and post-processing tables of CFD cases.
#include "vtank/flow/case/cfd_schema.hpp"
#include "vtank/fv/convection_scheme.hpp"
#include "vtank/fv/fvm.hpp"
#include "vtank/fv/gradient.hpp"

namespace vtank::flow::detail {

config::Schema<RunSettings> solver_schema() {
  using R = RunSettings;
  const SolverSettings d; // the solver's defaults
  config::Schema<R> s("solver", "Pressure–velocity algorithm, time stepping and discretisation "
                                "(docs/flow-methods.md)");
  s.text("algorithm", &R::algorithm)
      .one_of({"simple", "simplec", "piso", "pimple"})
      .defaults("simple")
      .doc("simple/simplec: steady iterations; piso/pimple: transient time steps");
  s.integer("max_iterations", &R::max_iterations)
      .at_least(1)
      .defaults(2000)
      .doc("steady: iteration cap");
  s.number("tolerance", &R::tolerance)
      .positive()
      .defaults(1e-6)
      .doc("steady: converged when the initial residuals of u and p are below");
  s.number("end_time", &R::end_time)
      .unit("s")
      .positive()
      .defaults(1.0)
      .doc("transient: simulated time");
  s.text("time_scheme", &R::time_scheme)
      .one_of({"euler", "bdf2"})
      .defaults(d.time_scheme)
      .doc("transient: implicit Euler or BDF2 (second order)");
  s.number("dt", &R::dt)
      .unit("s")
      .positive()
      .defaults(d.dt)
      .doc("transient: (initial) time "
           "step");
  s.number("max_courant", &R::max_courant)
      .non_negative()
      .defaults(d.max_courant)
      .doc("transient: > 0 adapts Δt so that the largest Courant number stays below");
  s.number("max_dt", &R::max_dt)
      .unit("s")
      .positive()
      .defaults(1e300)
      .doc("bound of the "
           "adapted Δt");
  s.integer("n_outer", &R::n_outer)
      .at_least(1)
      .defaults(d.n_outer)
      .doc("pimple: maximum outer iterations per time step");
  s.integer("n_correctors", &R::n_correctors)
      .at_least(1)
      .defaults(d.n_correctors)
      .doc("piso/pimple: pressure correctors per outer iteration");
  s.integer("n_nonorth_correctors", &R::n_nonorth_correctors)
      .non_negative()
      .defaults(d.n_nonorth_correctors)
      .doc("extra pressure solves for the non-orthogonal correction");
  s.number("outer_tolerance", &R::outer_tolerance)
      .positive()
      .defaults(d.outer_tolerance)
      .doc("pimple: stop the outer iterations below this initial residual");
  s.number("relax_u", &R::relax_u)
      .range(0.01, 1.0)
      .defaults(d.relax_u)
      .doc("momentum under-relaxation (simple; pimple: all but the last outer iteration)");
  s.number("relax_p", &R::relax_p)
      .range(0.01, 1.0)
      .defaults(d.relax_p)
      .doc("pressure under-relaxation (simple)");
  s.number("simplec_floor", &R::simplec_floor)
      .range(1e-6, 1.0)
      .defaults(d.simplec_floor)
      .doc("simplec: lower bound of A - sum(a_N) as a fraction of A in V/(A - sum(a_N)); above "
           "u relaxation 1 - simplec_floor it over-corrects p by simplec_floor/(1 - relax_u)");
  s.integer("anderson_depth", &R::anderson_depth)
      .non_negative()
      .defaults(d.anderson_depth)
      .doc("simple/simplec: Anderson acceleration of the SIMPLE iteration on (u, p, flux) with "
           "this many difference columns (0: off); changes the path, not the converged solution");
  s.number("anderson_damping", &R::anderson_damping)
      .range(0.01, 1.0)
      .defaults(d.anderson_damping)
      .doc("simple/simplec: damping of the accelerated step (1: undamped)");
  s.integer("anderson_start", &R::anderson_start)
      .at_least(1)
      .defaults(d.anderson_start)
      .doc("simple/simplec: first accelerated SIMPLE iteration (plain SIMPLE before it)");
  s.text("convection", &R::convection)
      .defaults(d.convection)
      .doc("convection scheme of u (`vtank doc cfd` lists them), deferred correction to upwind");
  s.text("gradient", &R::gradient)
      .defaults(std::string("auto"))
      .doc("gradient scheme: auto (gauss_skew_corrected on meshes with skewed faces, else "
           "gauss_linear), gauss_linear, gauss_skew_corrected, least_squares, cell_limited "
           "<method> <k>, ...");
  s.text("laplacian", &R::laplacian)
      .defaults(d.laplacian)
      .doc("laplacian scheme: corrected, uncorrected, limited <ψ>");
  s.numbers("reference_point", &R::reference_point)
      .size(3)
      .unit("m")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("closed domains: the pressure is fixed in the cell nearest to this point");
  s.number("reference_pressure", &R::reference_pressure)
      .unit("m^2/s^2")
      .defaults(0.0)
      .doc("closed domains: kinematic pressure at reference_point");
  s.check([](const R &r, const config::Table &t) {
    at_key(t, "convection", [&] { (void)fv::make_convection_scheme(r.convection); });
    const std::string gradient = r.gradient == "auto" ? "gauss_linear" : r.gradient;
    at_key(t, "gradient", [&] { (void)fv::GradientScheme::parse(gradient); });
    at_key(t, "laplacian", [&] { (void)fv::LaplacianScheme::parse(r.laplacian, gradient); });
    const bool steady = r.algorithm == "simple" || r.algorithm == "simplec";
    const std::string why = "by a " + std::string(steady ? "steady" : "transient") +
                            " algorithm ('" + r.algorithm + "')";
    const std::vector<std::string> transient{"end_time",    "time_scheme",    "dt",
                                             "max_courant", "max_dt",         "n_correctors",
                                             "n_outer",     "outer_tolerance"};
    for (const auto &key :
         steady ? transient
                : std::vector<std::string>{"max_iterations", "tolerance", "anderson_depth",
                                           "anderson_damping", "anderson_start"}) {
      if (t.contains(key)) {
        t.fail(key, "key '" + key + "' is not used " + why);
      }
    }
    if (r.algorithm == "piso" && t.contains("n_outer")) {
      t.fail("n_outer", "piso does one outer iteration per step; use pimple for more");
    }
  });
  return s;
}

config::Schema<InitialSettings> initial_schema() {
  using I = InitialSettings;
  config::Schema<I> s("initial", "Uniform initial fields");
  s.numbers("velocity", &I::velocity)
      .size(3)
      .unit("m/s")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("initial velocity");
  s.number("pressure", &I::pressure)
      .unit("m^2/s^2")
      .defaults(0.0)
      .doc("initial kinematic "
           "pressure");
  s.text("map_from", &I::map_from)
      .defaults("")
      .doc("checkpoint directory of another run (any mesh, any rank count; relative to the case "
           "file): u and p mapped to this mesh's cell centres (containing source cell + "
           "least-squares gradient, second order; outside points: nearest cell), fluxes rebuilt "
           "from u; velocity and pressure are then not used");
  s.text("map_time", &I::map_time)
      .one_of({"source", "zero"})
      .defaults("source")
      .doc("map_from: start at the checkpoint's time (source) or at t = 0 (zero)");
  s.check([](const I &i, const config::Table &t) {
    if (i.map_from.empty() && t.contains("map_time"))
      t.fail("map_time", "map_time is only used with map_from");
    if (!i.map_from.empty() && (t.contains("velocity") || t.contains("pressure")))
      t.fail(t.contains("velocity") ? "velocity" : "pressure",
             "uniform initial values are not used with map_from");
  });
  return s;
}

config::Schema<OutputSettings> output_schema() {
  using O = OutputSettings;
  config::Schema<O> s("output", "What is written to the output folder and how often");
  s.boolean("write_fields", &O::write_fields)
      .defaults(true)
      .doc("write u and p as VTU (fields.pvd time series)");
  s.integer("fields_every", &O::fields_every)
      .non_negative()
      .defaults(0)
      .doc("fields every N steps/iterations (0: the final fields only)");
  s.integer("monitor_every", &O::monitor_every)
      .at_least(1)
      .defaults(1)
      .doc("forces.csv/probes.csv row every N steps/iterations");
  s.integer("log_every", &O::log_every)
      .at_least(1)
      .defaults(10)
      .doc("progress line every N steps/iterations");
  s.integer("checkpoint_every", &O::checkpoint_every)
      .non_negative()
      .defaults(0)
      .doc("write a checkpoint (checkpoints/step_<N>) every N steps/iterations, keeping the last "
           "two (0: none but the final one); vtank cfd --restart continues from one");
  s.boolean("checkpoint_at_end", &O::checkpoint_at_end)
      .defaults(true)
      .doc("write a checkpoint after the last step/iteration");
  return s;
}

config::Schema<ForceEntry> forces_schema() {
  using F = ForceEntry;
  config::Schema<F> s("forces", "Force and moment integration over patches (pressure and "
                                "viscous parts; columns <name>_Fx ... in forces.csv). "
                                "`patches` (array of strings, required) names the patches");
  s.text("name", &F::name).doc("name of the force set (column prefix)");
  s.numbers("centre", &F::centre)
      .size(3)
      .unit("m")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("moment reference point");
  s.number("reference_velocity", &F::reference_velocity)
      .unit("m/s")
      .positive()
      .defaults(1.0)
      .doc("U of the coefficients C = F / (½ ρ U² A)");
  s.number("reference_area", &F::reference_area)
      .unit("m^2")
      .positive()
      .defaults(1.0)
      .doc("A of the coefficients (2-D slabs: length × thickness)");
  s.number("reference_length", &F::reference_length)
      .unit("m")
      .positive()
      .defaults(1.0)
      .doc("L of the moment coefficients C_M = M / (½ ρ U² A L)");
  return s;
}

config::Schema<ProbeSettings> probe_schema() {
  using P = ProbeSettings;
  config::Schema<P> s("probes", "Point values of u, v, w, p (columns <name>_u ... in "
                                "probes.csv), cell value + gradient correction");
  s.text("name", &P::name).doc("probe name (column prefix)");
  s.numbers("location", &P::location).size(3).unit("m").doc("point");
  return s;
}

config::Schema<LineSampleSettings> line_sample_schema() {
  using L = LineSampleSettings;
  config::Schema<L> s("line_samples",
                      "Values along a line, written at the end to <name>.csv with the columns "
                      "`coordinate` and `fields` (array of u, v, w, p; required)");
  s.text("name", &L::name).doc("file name (without .csv)");
  s.numbers("start", &L::start).size(3).unit("m").doc("first point");
  s.numbers("end", &L::end).size(3).unit("m").doc("last point");
  s.integer("n_points", &L::n_points).at_least(2).defaults(101).doc("points, evenly spaced");
  s.text("coordinate", &L::coordinate)
      .one_of({"x", "y", "z", "distance"})
      .defaults("distance")
      .doc("first column: a coordinate of the point or the distance from start");
  return s;
}

} // namespace vtank::flow::detail
