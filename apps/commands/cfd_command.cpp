// `vtank cfd CASE [--set k=v] [-o DIR] [--check] [--restart CHECKPOINT|latest]` (also under
// mpirun): incompressible flow (docs/flow.md). Mesh → partition → solver → (restart or mapped
// start) → steady iterations or time steps → outputs and checkpoints.
#include "commands/commands.hpp"

#if VTANK_HAS_FLOW && VTANK_HAS_IO
#include "commands/case_input.hpp"
#include "commands/cfd_outputs.hpp"
#include "commands/cfd_restart.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/error.hpp"
#include "vtank/core/log.hpp"
#include "vtank/flow/case/cfd_case.hpp"
#include "vtank/flow/restart/mapped_start.hpp"
#include "vtank/flow/restart/solver_checkpoint.hpp"
#include "vtank/linalg/petsc_session.hpp"
#include "vtank/mesh/partition.hpp"
#include "vtank/par/communicator.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

namespace vtank::apps {

namespace {

struct CfdOptions {
  CaseInput input;
  std::filesystem::path output;
  bool check = false;
  std::string restart; ///< checkpoint directory, or "latest" (newest in <output>/checkpoints)
};

std::string resolved_text(const CfdOptions &o, const toml::table &resolved) {
  std::ostringstream text;
  text << "# Resolved case written by vtank " << VTANK_VERSION << " (every default filled in).\n"
       << "# Case file: " << o.input.file.string() << "\n";
  for (const auto &assignment : o.input.overrides) {
    text << "# --set " << assignment << "\n";
  }
  if (!o.restart.empty()) {
    text << "# --restart " << o.restart << "\n";
  }
  text << resolved << "\n";
  return text.str();
}

std::string json_vec(const Vec3 &v) {
  return fmt::format("[{:.10g}, {:.10g}, {:.10g}]", v[0], v[1], v[2]);
}

struct RunStats {
  int steps = 0;      ///< steps/iterations in all (a restart continues the count)
  int first_step = 0; ///< steps/iterations done before this run (restart)
  bool converged = false;
  double wall_s = 0.0;
  flow::StepReport last;
};

std::string summary_json(const flow::CfdCase &c, Index global_cells, int ranks,
                         const flow::IncompressibleSolver &solver, const RunStats &s,
                         const CfdOutputs &out) {
  std::string j = "{\n";
  j += fmt::format("  \"title\": \"{}\",\n  \"algorithm\": \"{}\",\n  \"steady\": {},\n", c.title,
                   c.run.algorithm, c.is_steady() ? "true" : "false");
  j += fmt::format("  \"cells\": {},\n  \"ranks\": {},\n  \"nu\": {:.10g},\n", global_cells, ranks,
                   solver.nu());
  j += fmt::format("  \"{}\": {},\n", c.is_steady() ? "iterations" : "steps", s.steps);
  if (c.is_steady()) {
    j += fmt::format("  \"converged\": {},\n", s.converged ? "true" : "false");
  } else {
    j += fmt::format("  \"time\": {:.10g},\n  \"dt\": {:.10g},\n", solver.time(), solver.dt());
  }
  j += fmt::format("  \"residual_u\": {:.6g},\n  \"residual_p\": {:.6g},\n  \"continuity\": "
                   "{:.6g},\n",
                   s.last.residual_u, s.last.residual_p, s.last.continuity);
  const int done = s.steps - s.first_step;
  if (s.first_step > 0) {
    j += fmt::format("  \"restarted_from\": {},\n", s.first_step);
  }
  j += fmt::format("  \"wall_time_s\": {:.6g},\n  \"wall_time_per_step_ms\": {:.6g},\n", s.wall_s,
                   done > 0 ? 1e3 * s.wall_s / done : 0.0);
  j += "  \"forces\": {";
  for (std::size_t i = 0; i < out.last_forces().size(); ++i) {
    const auto &f = out.last_forces()[i];
    j += fmt::format("{}\n    \"{}\": {{\"force\": {}, \"pressure\": {}, \"viscous\": {}, "
                     "\"moment\": {}, \"coefficients\": {}, \"moment_coefficients\": {}}}",
                     i > 0 ? "," : "", f.name, json_vec(f.result.total()),
                     json_vec(f.result.pressure), json_vec(f.result.viscous),
                     json_vec(f.result.moment()), json_vec(f.coefficients),
                     json_vec(f.moment_coefficients));
  }
  j += out.last_forces().empty() ? "},\n" : "\n  },\n";
  j += "  \"probes\": {";
  for (std::size_t i = 0; i < out.last_probe_pressure().size(); ++i) {
    j += fmt::format("{}\n    \"{}\": {{\"velocity\": {}, \"p\": {:.10g}}}", i > 0 ? "," : "",
                     c.probes[i].name, json_vec(out.last_probe_velocity()[i]),
                     out.last_probe_pressure()[i]);
  }
  j += out.last_probe_pressure().empty() ? "},\n" : "\n  },\n";
  j += "  \"files\": [";
  const auto files = out.files();
  for (std::size_t i = 0; i < files.size(); ++i) {
    j += fmt::format("{}\"{}\"", i > 0 ? ", " : "", files[i]);
  }
  j += ", \"resolved_case.toml\", \"summary.json\"]\n}\n";
  return j;
}

/// TOML text of the case's [mesh] table as given (with --set overrides; file paths absolute)
/// for the checkpoint manifests (a mapped start rebuilds the mesh from it).
std::string mesh_table_text(const flow::CfdCase &c, const toml::table &root) {
  toml::table mesh;
  if (const auto *t = root.get_as<toml::table>("mesh")) {
    mesh = *t;
  }
  if (c.mesh.generator == "file") {
    mesh.insert_or_assign("file", c.mesh.file);
  }
  std::ostringstream text;
  text << toml::table{{"mesh", mesh}} << "\n";
  return text.str();
}

bool finite(const flow::StepReport &r) {
  return std::isfinite(r.residual_u) && std::isfinite(r.residual_p) && std::isfinite(r.continuity);
}

int run(const CfdOptions &o) {
  // A serial run (no launcher) needs no MPI: starting and finalising Open MPI as a singleton
  // costs ≈ 0.03 s of CPU and 0.07 s of wall time (docs/flow-performance.md, tenth round).
  const par::MpiSession mpi(nullptr, nullptr, par::MpiSession::Serial::without_mpi);
  const auto comm = par::Communicator::world();
  const auto document = load_case(o.input);
  toml::table resolved;
  const flow::CfdCase c = flow::parse_cfd_case(document.root(), &resolved);
  // PETSc only when a linear solver of the case uses it (symgs, amg and cg + amg do not); the
  // guard is released before MPI is finalised.
  std::optional<linalg::PetscSession> petsc;
  if (c.run.momentum_solver.uses_petsc() || c.run.pressure_solver.uses_petsc()) {
    petsc.emplace();
  }
  // The whole mesh lives only until it is distributed (each rank then keeps its part alone).
  auto global = std::make_unique<mesh::PolyMesh>(flow::build_case_mesh(c.mesh));
  const Index global_cells = global->n_cells();
  flow::check_case_against_mesh(c, *global, document.root());
  if (!o.restart.empty() && !c.initial.map_from.empty()) {
    throw InputError(SourceLocation{o.input.file.string(), 0, "initial.map_from"},
                     "--restart continues a run; map_from starts a new one (use one of them)");
  }
  if (o.check) {
    if (comm.is_root()) {
      log::info("{}: ok ({} cells, {} patches)", o.input.file.string(), global_cells,
                global->patches().size());
    }
    return 0;
  }
  const auto output = o.output.empty() ? default_output_directory(o.input.file) : o.output;
  if (comm.is_root()) {
    std::filesystem::create_directories(output);
    write_file_atomically(output / "resolved_case.toml", resolved_text(o, resolved));
  }
  comm.barrier();
  mesh::PolyMesh local = mesh::distribute(std::move(*global), comm);
  global.reset();
  const fv::FvMesh fv(local);
  flow::IncompressibleSolver solver(fv, c.fluid.kinematic_viscosity(), flow::flow_boundaries(c),
                                    c.run.solver_settings());
  RunStats s;
  const std::string mesh_table = mesh_table_text(c, document.root().raw());
  if (!o.restart.empty()) {
    const std::string from =
        o.restart == "latest" ? flow::latest_checkpoint(output.string()) : o.restart;
    const auto info = flow::read_checkpoint_info(from);
    flow::restore_solver_checkpoint(from, solver);
    s.first_step = static_cast<int>(info.step);
    continue_monitor_files(output, from, info, comm);
    if (comm.is_root()) {
      log::info("restart from {}: {} {}, t = {:.10g}, next dt = {:.6g}", from,
                c.is_steady() ? "iteration" : "step", info.step, solver.time(), solver.dt());
    }
  } else if (!c.initial.map_from.empty()) {
    const auto r = flow::map_checkpoint(c.initial.map_from, solver, c.initial.map_time == "source");
    if (comm.is_root()) {
      log::info("mapped start from {} ({} cells, step {}, t = {:.10g}) onto {} cells: containing "
                "cell + least-squares gradient; {} cell centres outside the source mesh took "
                "their nearest source cell's value (at most {:.3g} m from its centre); start "
                "t = {:.10g}",
                c.initial.map_from, r.source_cells, r.source_step, r.source_time, r.target_cells,
                r.outside, r.max_outside_distance, solver.time());
    }
  } else {
    for (auto &u : solver.velocity().values()) {
      u = flow::to_vec3(c.initial.velocity);
    }
    for (auto &p : solver.pressure().values()) {
      p = c.initial.pressure;
    }
    solver.initialise_fluxes();
  }
  s.steps = s.first_step;
  if (!c.is_steady() && solver.time() >= c.run.end_time * (1.0 - 1e-9) && comm.is_root()) {
    log::warning("the run starts at t = {:.10g} >= solver.end_time = {:.10g}: no steps (raise "
                 "end_time to continue)",
                 solver.time(), c.run.end_time);
  }
  CfdOutputs out(c, fv, comm, output, !o.restart.empty());
  if (!c.output.write_fields) {
    // Nothing point-based is needed after this (probes and line samples are located, no field
    // output): free the point coordinates and face-point lists (≈ 90 B per hexahedral cell).
    local.release_points();
  }
  if (comm.is_root()) {
    log::info("vtank cfd {}: {} cells on {} rank(s), nu = {:.6g} m^2/s, {} -> {}",
              o.input.file.string(), global_cells, comm.size(), solver.nu(), c.run.algorithm,
              output.string());
  }
  int last_checkpoint = -1;
  const auto checkpoint = [&] {
    flow::write_solver_checkpoint(flow::checkpoint_path(output.string(), s.steps), solver,
                                  mesh_table);
    flow::prune_checkpoints(output.string(), 2, comm.is_root());
    last_checkpoint = s.steps;
  };
  const auto start = std::chrono::steady_clock::now();
  const double end = c.run.end_time * (1.0 - 1e-9);
  while (c.is_steady() ? s.steps < c.run.max_iterations : solver.time() < end) {
    s.last = solver.advance();
    ++s.steps;
    if (!finite(s.last)) {
      throw RunError(fmt::format("the solution diverged at {} {} (residuals not finite)",
                                 c.is_steady() ? "iteration" : "step", s.steps));
    }
    out.after_step(solver, s.last, s.steps);
    if (comm.is_root() && s.steps % c.output.log_every == 0) {
      log::info("{} {:6d}  t {:.6g}  res u {:.3e}  p {:.3e}  cont {:.3e}  Co {:.3g}",
                c.is_steady() ? "iteration" : "step", s.steps, solver.time(), s.last.residual_u,
                s.last.residual_p, s.last.continuity, s.last.max_courant);
    }
    if (c.output.checkpoint_every > 0 && s.steps % c.output.checkpoint_every == 0) {
      checkpoint();
    }
    if (c.is_steady() && s.last.residual_u < c.run.tolerance &&
        s.last.residual_p < c.run.tolerance) {
      s.converged = true;
      break;
    }
  }
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.finish(solver, s.steps);
  if (c.output.checkpoint_at_end && last_checkpoint != s.steps) {
    checkpoint();
  }
  if (comm.is_root()) {
    write_file_atomically(output / "summary.json",
                          summary_json(c, global_cells, comm.size(), solver, s, out));
    log::info("{} {} {} in {:.2f} s ({:.3g} ms each){}; outputs in {}",
              c.is_steady() ? "steady" : "transient", s.steps - s.first_step,
              c.is_steady() ? "iterations" : "steps", s.wall_s,
              s.steps > s.first_step ? 1e3 * s.wall_s / (s.steps - s.first_step) : 0.0,
              c.is_steady() ? (s.converged ? ", converged" : ", NOT converged") : "",
              output.string());
  }
  return 0;
}

} // namespace

void add_cfd_command(CLI::App &app, Action &action) {
  auto *command = app.add_subcommand(
      "cfd", "Run an incompressible flow case (steady SIMPLE/SIMPLEC, transient PISO/PIMPLE; "
             "also under mpirun)");
  auto options = std::make_shared<CfdOptions>();
  add_case_options(*command, options->input);
  command->add_option("-o,--output", options->output,
                      "Output folder (default: <case folder>/output)");
  command->add_flag("--check", options->check, "Validate the case and its mesh without running it");
  command->add_option("--restart", options->restart,
                      "Continue from a checkpoint directory (<output>/checkpoints/step_N), or "
                      "'latest' for the newest in the output folder");
  command->callback([options, &action] { action = [options] { return run(*options); }; });
}

} // namespace vtank::apps
#endif
