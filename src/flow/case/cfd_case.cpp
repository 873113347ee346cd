#include "vtank/flow/case/cfd_case.hpp"

#include "vtank/core/config/schema_support.hpp"
#include "vtank/flow/case/cfd_schema.hpp"
#include "vtank/fv/convection_scheme.hpp"

#include <algorithm>

#include <set>

namespace vtank::flow {

namespace {

config::Schema<CfdCase> make_case_schema() {
  config::Schema<CfdCase> s("cfd case",
                            "Incompressible laminar flow case (vtank cfd; docs/flow.md)");
  s.integer("format_version", &CfdCase::format_version)
      .range(1, 1)
      .doc("case file format "
           "version");
  s.text("title", &CfdCase::title).defaults("").doc("title of the case");
  s.table("mesh", &CfdCase::mesh, detail::mesh_schema());
  s.table("fluid", &CfdCase::fluid, detail::fluid_schema());
  s.tables("boundary", &CfdCase::boundaries, detail::boundary_schema())
      .doc("one entry per patch of the mesh (empty patches excepted)");
  s.table("solver", &CfdCase::run, detail::solver_schema());
  s.table("initial", &CfdCase::initial, detail::initial_schema());
  s.table("output", &CfdCase::output, detail::output_schema());
  s.tables("probes", &CfdCase::probes, detail::probe_schema()).doc("point monitors");
  s.check([](const CfdCase &c, const config::Table &t) {
    if (c.boundaries.empty()) {
      t.fail("", "missing [[boundary]] entries (one per patch of the mesh)");
    }
    std::set<std::string> names;
    for (const auto &p : c.probes) {
      if (!names.insert(p.name).second) {
        t.fail("probes", "probe name '" + p.name + "' is used twice");
      }
    }
  });
  return s;
}

const config::Schema<CfdCase> &case_schema() {
  static const config::Schema<CfdCase> schema = make_case_schema();
  return schema;
}

/// An array of strings at `key` (InputError unless it is one, non-empty, with allowed items).
std::vector<std::string> read_strings(const config::Table &t, const std::string &key,
                                      const std::vector<std::string> &allowed = {}) {
  const auto *node = t.get(key);
  if (node == nullptr) {
    t.fail("", "missing required key '" + key + "' (an array of strings)");
  }
  const auto *array = node->as_array();
  if (array == nullptr || array->empty()) {
    t.fail(key, "expected a non-empty array of strings, got " + config::describe_type(*node));
  }
  std::vector<std::string> items;
  for (const auto &element : *array) {
    if (!element.is_string()) {
      t.fail(key, "expected strings, got " + config::describe_type(element));
    }
    items.push_back(*element.value<std::string>());
    if (!allowed.empty() &&
        std::find(allowed.begin(), allowed.end(), items.back()) == allowed.end()) {
      t.fail(key, "unknown value '" + items.back() + "'; valid: " + config::join(allowed) +
                      config::did_you_mean(items.back(), allowed));
    }
  }
  return items;
}

/// [solvers.U] and [solvers.p]: linalg::solver_options_schema(); U defaults to BiCGStab +
/// block-Jacobi ILU (asymmetric matrices) for every key it does not give.
void parse_linear_solvers(const config::Table &root, RunSettings &run, toml::table *resolved) {
  static const toml::table empty;
  const config::Table solvers =
      root.contains("solvers") ? root.table("solvers") : root.wrap(empty, "solvers");
  for (auto &&[key, node] : solvers.raw()) {
    const std::string name(key.str());
    if (name != "U" && name != "p") {
      throw InputError(solvers.location_of(node, solvers.child_path(name)),
                       "unknown key '" + name + "'" + config::did_you_mean(name, {"U", "p"}) +
                           " (linear solvers exist for U and p)");
    }
  }
  const auto &schema = linalg::solver_options_schema();
  toml::table resolved_solvers, resolved_u, resolved_p;
  const auto sub = [&](const char *name) {
    return solvers.contains(name) ? solvers.table(name)
                                  : solvers.wrap(empty, solvers.child_path(name));
  };
  const config::Table p = sub("p");
  run.pressure_solver = schema.parse(p, &resolved_p);
  const config::Table u_user = sub("U");
  const auto momentum = linalg::SolverOptions::asymmetric_default();
  toml::table u_merged{{"solver", momentum.solver},
                       {"preconditioner", momentum.preconditioner},
                       {"tolerance", momentum.tolerance}};
  for (auto &&[key, node] : u_user.raw()) {
    u_merged.insert_or_assign(key, node);
  }
  run.momentum_solver = schema.parse(u_user.wrap(u_merged, u_user.key_path()), &resolved_u);
  // The merged copies carry no source position, so the schema cannot tell the user's
  // preconditioner from the default: checked here on the user's own table.
  if (u_user.contains("preconditioner")) {
    const std::string ignored = linalg::ignored_preconditioner(run.momentum_solver);
    if (!ignored.empty())
      u_user.fail("preconditioner", ignored);
  }
  if (resolved) {
    resolved_solvers.insert_or_assign("U", std::move(resolved_u));
    resolved_solvers.insert_or_assign("p", std::move(resolved_p));
    resolved->insert_or_assign("solvers", std::move(resolved_solvers));
  }
}

/// A steady run stops when the initial residuals of u and p fall below solver.tolerance; each
/// linear solve leaves its residual just under its own tolerance, so the next initial residual
/// floors there and a smaller solver.tolerance could never be met.
void check_steady_tolerance(const config::Table &root, const RunSettings &run) {
  if (run.algorithm != "simple" && run.algorithm != "simplec")
    return;
  for (const auto &[name, options] :
       {std::pair<const char *, const linalg::SolverOptions &>{"p", run.pressure_solver},
        {"U", run.momentum_solver}}) {
    if (run.tolerance < options.tolerance) {
      const std::string msg = "steady tolerance " + config::format_number(run.tolerance) +
                              " is below [solvers." + name + "] tolerance " +
                              config::format_number(options.tolerance) +
                              ": the initial residuals cannot fall below the linear solver's "
                              "tolerance, so the run could never converge (lower solvers." +
                              name + ".tolerance)";
      if (root.contains("solver"))
        root.table("solver").fail("tolerance", msg);
      root.fail("solver", msg);
    }
  }
}

template <class Entry, class Extra>
std::vector<Entry> parse_entries(const config::Table &root, const std::string &key,
                                 const config::Schema<Entry> &schema, const std::string &list_key,
                                 toml::table *resolved, Extra read_list) {
  std::vector<Entry> entries;
  std::set<std::string> names;
  if (!root.contains(key)) {
    return entries;
  }
  config::detail::parse_array_of_tables(
      root, key, resolved, [&](const config::Table &element, toml::table *element_resolved) {
        Entry entry = schema.parse(element, element_resolved, {list_key});
        read_list(entry, element);
        if (!names.insert(entry.name).second) {
          element.fail("name", "name '" + entry.name + "' is used twice in [[" + key + "]]");
        }
        if (entry.name.empty() || entry.name.find_first_of("/\\ ") != std::string::npos) {
          element.fail("name", "names must be non-empty, without spaces or slashes");
        }
        entries.push_back(std::move(entry));
      });
  return entries;
}

} // namespace

double FluidSettings::kinematic_viscosity() const {
  if (nu) {
    return *nu;
  }
  if (viscosity) {
    return *viscosity / *density;
  }
  return *reference_velocity * *reference_length / *Re;
}

Vec3 to_vec3(const std::vector<double> &v) {
  return v.size() == 3 ? Vec3(v[0], v[1], v[2]) : Vec3::Zero();
}

ForceSettings ForceEntry::settings(double density) const {
  ForceSettings s;
  s.name = name;
  s.patches = patches;
  s.centre = to_vec3(centre);
  s.density = density;
  s.reference_velocity = reference_velocity;
  s.reference_area = reference_area;
  s.reference_length = reference_length;
  return s;
}

SolverSettings RunSettings::solver_settings() const {
  SolverSettings s;
  s.algorithm = algorithm == "simplec"  ? Algorithm::simplec
                : algorithm == "piso"   ? Algorithm::piso
                : algorithm == "pimple" ? Algorithm::pimple
                                        : Algorithm::simple;
  s.time_scheme = time_scheme;
  s.dt = dt;
  s.max_courant = max_courant;
  s.max_dt = max_dt;
  s.n_outer = algorithm == "piso" ? 1 : n_outer;
  s.n_correctors = n_correctors;
  s.n_nonorth_correctors = n_nonorth_correctors;
  s.outer_tolerance = outer_tolerance;
  s.relax_u = relax_u;
  s.relax_p = relax_p;
  s.simplec_floor = simplec_floor;
  s.anderson_depth = anderson_depth;
  s.anderson_damping = anderson_damping;
  s.anderson_start = anderson_start;
  s.convection = convection;
  s.gradient = gradient;
  s.laplacian = laplacian;
  s.momentum_solver = momentum_solver;
  s.pressure_solver = pressure_solver;
  s.reference_point = to_vec3(reference_point);
  s.reference_pressure = reference_pressure;
  return s;
}

CfdCase parse_cfd_case(const config::Table &root, toml::table *resolved) {
  CfdCase c = case_schema().parse(root, resolved, {"solvers", "forces", "line_samples"});
  if (c.mesh.generator == "file") {
    c.mesh.file = (root.base_directory() / c.mesh.file).lexically_normal().string();
  }
  if (!c.initial.map_from.empty()) {
    c.initial.map_from = (root.base_directory() / c.initial.map_from).lexically_normal().string();
  }
  for (std::size_t i = 0; i < c.boundaries.size(); ++i) {
    c.boundaries[i].location = root.location_of(*root.get("boundary")->as_array()->get(i),
                                                "boundary[" + std::to_string(i) + "]")
                                   .describe();
  }
  parse_linear_solvers(root, c.run, resolved);
  check_steady_tolerance(root, c.run);
  c.forces = parse_entries(
      root, "forces", detail::forces_schema(), "patches", resolved,
      [](ForceEntry &e, const config::Table &t) { e.patches = read_strings(t, "patches"); });
  c.line_samples = parse_entries(root, "line_samples", detail::line_sample_schema(), "fields",
                                 resolved, [](LineSampleSettings &e, const config::Table &t) {
                                   e.fields = read_strings(t, "fields", {"u", "v", "w", "p"});
                                 });
  std::set<std::string> files;
  for (const auto &l : c.line_samples) {
    for (const char *reserved : {"residuals", "forces", "probes"}) {
      if (l.name == reserved) {
        root.fail("line_samples", "line sample name '" + l.name + "' is reserved");
      }
    }
  }
  return c;
}

std::vector<FlowBoundary> flow_boundaries(const CfdCase &c) {
  std::vector<FlowBoundary> out;
  for (const auto &b : c.boundaries) {
    FlowBoundary f;
    f.patch = b.patch;
    f.type = *flow_boundary_type(b.type);
    const Vec3 velocity = to_vec3(b.velocity);
    if (b.profile == "parabolic") {
      const int axis = b.profile_axis == "x" ? 0 : b.profile_axis == "y" ? 1 : 2;
      const double lo = b.profile_range[0], hi = b.profile_range[1];
      f.velocity = fv::PatchValue<Vec3>(
          fv::PatchValue<Vec3>::Function([velocity, axis, lo, hi](const Vec3 &x, double) {
            const double s = std::clamp((x[axis] - lo) / (hi - lo), 0.0, 1.0);
            return Vec3(4.0 * s * (1.0 - s) * velocity);
          }));
    } else {
      f.velocity = fv::PatchValue<Vec3>(velocity);
    }
    f.pressure = b.pressure;
    f.translation = to_vec3(b.translation);
    f.angular_velocity = to_vec3(b.angular_velocity);
    f.centre = to_vec3(b.centre);
    out.push_back(std::move(f));
  }
  return out;
}

} // namespace vtank::flow

namespace vtank::flow {

void write_cfd_reference(std::ostream &out) {
  case_schema().write_markdown(out);
  detail::forces_schema().write_markdown(out, "forces[]", 3);
  detail::line_sample_schema().write_markdown(out, "line_samples[]", 3);
  out << "### `[solvers.U]`, `[solvers.p]` linear solvers\n\n"
      << "The keys of `vtank doc linear-solver` for the momentum (U) and pressure (p) "
         "equations. p defaults to cg + boomeramg, tolerance 1e-6; U to bicgstab + bjacobi_ilu, "
         "tolerance 1e-8, for every key not given.\n\n";
  out << "### Convection schemes (`solver.convection`)\n\n";
  for (const auto &name : fv::convection_schemes().names()) {
    out << "- `" << name << "`: " << fv::convection_schemes().doc(name) << "\n";
  }
  out << "\n";
}

} // namespace vtank::flow
