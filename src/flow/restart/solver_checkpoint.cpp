// Checkpoint files of IncompressibleSolver (see solver_checkpoint.hpp for the layout).
#include "vtank/flow/restart/solver_checkpoint.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/config/document.hpp"
#include "vtank/core/error.hpp"
#include "vtank/flow/restart/checkpoint_format.hpp"
#include "vtank/flow/solver_impl.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vtank::flow {

/// The solver's internals for checkpoints (friend of IncompressibleSolver).
struct SolverStateAccess {
  static IncompressibleSolver::Impl &impl(IncompressibleSolver &s) { return *s.impl_; }
  static const IncompressibleSolver::Impl &impl(const IncompressibleSolver &s) { return *s.impl_; }
};

namespace fs = std::filesystem;
using detail::CheckpointHeader;

namespace {

std::span<const double> flat(const std::vector<Vec3> &v) {
  return {v.empty() ? nullptr : v.front().data(), 3 * v.size()};
}
std::span<double> flat(std::vector<Vec3> &v) {
  return {v.empty() ? nullptr : v.front().data(), 3 * v.size()};
}

std::string rank_file(const fs::path &dir, int rank) {
  return (dir / fmt::format("rank_{}.bin", rank)).string();
}

} // namespace

void write_solver_checkpoint(const std::string &dir, const IncompressibleSolver &solver,
                             const std::string &mesh_table) {
  const auto &s = SolverStateAccess::impl(solver);
  const auto &m = s.fv->mesh();
  const auto &comm = m.halo().comm();
  const fs::path final_dir(dir), partial(dir + ".partial");
  if (comm.is_root()) {
    fs::remove_all(partial);
    fs::create_directories(partial);
  }
  comm.barrier();
  CheckpointHeader h = detail::fingerprint(m);
  h.steady = s.steady ? 1 : 0;
  h.time = s.time.time();
  h.step = s.steady ? s.iteration : s.time.step();
  h.dt = s.time.dt();
  h.last_dt = s.time.last_dt();
  h.dt_old = s.time.dt_old();
  h.n_old = s.steady ? 0 : s.u.n_old_levels();
  std::vector<detail::ArrayOut> arrays;
  const auto nc = static_cast<std::size_t>(m.n_cells());
  arrays.emplace_back("global_cell", nc, [&m](std::size_t c) {
    return static_cast<double>(m.global_cell(static_cast<Index>(c)));
  });
  arrays.emplace_back("centres", 3 * nc, [&m](std::size_t i) {
    return m.cell_centre(static_cast<Index>(i / 3))[static_cast<Index>(i % 3)];
  });
  arrays.emplace_back("U", flat(s.u.values()));
  arrays.emplace_back("p", std::span<const double>(s.p.values()));
  arrays.emplace_back("flux", std::span<const double>(s.flux));
  if (h.n_old >= 1) {
    arrays.emplace_back("U_old", flat(s.u.old_time(1)));
    arrays.emplace_back("flux_old", std::span<const double>(s.flux_old));
  }
  detail::write_rank_file(rank_file(partial, comm.rank()), h, arrays);
  comm.barrier();
  if (comm.is_root()) {
    std::ostringstream manifest;
    manifest << "# vtank solver checkpoint (docs/flow.md); rank_<r>.bin hold the arrays\n"
             << "format_version = " << detail::kFormatVersion << "\n"
             << "ranks = " << comm.size() << "\n"
             << "step = " << h.step << "\n"
             << fmt::format("time = {:.17g}\n", h.time)
             << "steady = " << (s.steady ? "true" : "false") << "\n\n"
             << mesh_table << "\n";
    write_file_atomically(partial / "manifest.toml", manifest.str());
    const fs::path old(dir + ".old");
    fs::remove_all(old);
    if (fs::exists(final_dir))
      fs::rename(final_dir, old);
    fs::rename(partial, final_dir);
    fs::remove_all(old);
  }
  comm.barrier();
}

CheckpointInfo read_checkpoint_info(const std::string &dir) {
  const fs::path file = fs::path(dir) / "manifest.toml";
  if (!fs::is_directory(dir))
    throw InputError(SourceLocation{dir, 0, ""}, "no such checkpoint directory");
  if (!fs::is_regular_file(file))
    throw InputError(SourceLocation{file.string(), 0, ""},
                     "not a complete checkpoint (manifest.toml is missing)");
  const auto doc = config::Document::parse_file(file);
  const auto root = doc.root();
  const auto *raw = &root.raw();
  const auto need = [&](const char *key) {
    if (!raw->contains(key))
      root.fail("", std::string("missing key '") + key + "' in the checkpoint manifest");
    return (*raw)[key];
  };
  CheckpointInfo info;
  info.directory = dir;
  info.format_version = static_cast<int>(need("format_version").value_or<std::int64_t>(0));
  if (info.format_version != detail::kFormatVersion)
    root.fail("format_version", fmt::format("checkpoint format {} is not readable by this vtank "
                                            "(format {})",
                                            info.format_version, detail::kFormatVersion));
  info.ranks = static_cast<int>(need("ranks").value_or<std::int64_t>(0));
  info.step = need("step").value_or<std::int64_t>(-1);
  info.time = need("time").value_or(0.0);
  info.steady = need("steady").value_or(false);
  if (info.ranks < 1 || info.step < 0)
    root.fail("ranks", "malformed checkpoint manifest (ranks >= 1, step >= 0)");
  if (const auto *mesh = raw->get_as<toml::table>("mesh")) {
    std::ostringstream text;
    text << toml::table{{"mesh", *mesh}};
    info.mesh_table = text.str();
  }
  return info;
}

void restore_solver_checkpoint(const std::string &dir, IncompressibleSolver &solver) {
  auto &s = SolverStateAccess::impl(solver);
  const auto &m = s.fv->mesh();
  const auto &comm = m.halo().comm();
  const CheckpointInfo info = read_checkpoint_info(dir);
  const std::string file = rank_file(dir, comm.rank());
  if (info.ranks != comm.size())
    throw InputError(SourceLocation{file, 0, ""},
                     fmt::format("written by {} rank(s); this run has {} (a restart needs the same "
                                 "rank count; [initial] map_from takes a checkpoint to another)",
                                 info.ranks, comm.size()));
  detail::RankFileReader r(file);
  const CheckpointHeader h = r.header();
  detail::check_same_mesh(h, detail::fingerprint(m), comm.rank(), file);
  if ((h.steady != 0) != s.steady)
    r.fail(fmt::format("written by a {} run; this case is {}", h.steady ? "steady" : "transient",
                       s.steady ? "steady" : "transient"));
  const auto nt = static_cast<std::size_t>(m.n_total_cells());
  std::vector<double> skip;
  r.read("global_cell", skip, static_cast<std::size_t>(m.n_cells()));
  r.read("centres", skip, 3 * static_cast<std::size_t>(m.n_cells()));
  r.read("U", flat(s.u.values()), 3 * nt);
  r.read("p", std::span<double>(s.p.values()), nt);
  r.read("flux", std::span<double>(s.flux), s.flux.size());
  if (h.n_old >= 1) {
    // The old level through the field's own shift (old ← values): u^{n−1}, then u^n.
    const std::vector<Vec3> u_now = s.u.values();
    r.read("U_old", flat(s.u.values()), 3 * nt);
    s.u.store_old_time();
    std::copy(u_now.begin(), u_now.end(), s.u.values().begin());
    r.read("flux_old", std::span<double>(s.flux_old), s.flux_old.size());
  }
  r.finish();
  if (s.steady) {
    s.iteration = static_cast<int>(h.step);
  } else {
    double dt = s.settings.max_courant > 0.0 ? std::min(h.dt, s.settings.max_dt) : s.settings.dt;
    s.time.restore(h.time, static_cast<int>(h.step), dt, h.last_dt, h.dt_old);
    s.flux_prev = s.flux;
  }
  s.update_face_kinds();
  s.u.correct_boundary_conditions(s.steady ? 0.0 : h.time);
  s.p.correct_boundary_conditions(s.steady ? 0.0 : h.time);
}

CheckpointFields read_checkpoint_fields(const std::string &dir) {
  CheckpointFields out;
  out.info = read_checkpoint_info(dir);
  for (int rank = 0; rank < out.info.ranks; ++rank) {
    detail::RankFileReader r(rank_file(dir, rank));
    const CheckpointHeader h = r.header();
    const auto nc = static_cast<std::size_t>(h.n_cells);
    std::vector<double> ids, centres, u, p;
    r.read("global_cell", ids, nc);
    r.read("centres", centres, 3 * nc);
    r.read("U", u, 3 * static_cast<std::size_t>(h.n_total_cells));
    r.read("p", p, static_cast<std::size_t>(h.n_total_cells));
    r.skip_rest();
    r.finish();
    const auto n_global = static_cast<std::size_t>(h.global_cells);
    if (out.u.empty()) {
      out.centres.assign(n_global, Vec3::Zero());
      out.u.assign(n_global, Vec3::Zero());
      out.p.assign(n_global, 0.0);
    } else if (out.u.size() != n_global) {
      r.fail("its global cell count differs from rank 0's");
    }
    for (std::size_t c = 0; c < nc; ++c) {
      if (!(ids[c] >= 0.0 && ids[c] < static_cast<double>(n_global)))
        r.fail("global cell id out of range");
      const auto g = static_cast<std::size_t>(ids[c]);
      out.centres[g] = Vec3(centres[3 * c], centres[3 * c + 1], centres[3 * c + 2]);
      out.u[g] = Vec3(u[3 * c], u[3 * c + 1], u[3 * c + 2]);
      out.p[g] = p[c];
    }
  }
  return out;
}

void set_start_time(IncompressibleSolver &solver, double time) {
  auto &s = SolverStateAccess::impl(solver);
  if (s.steady)
    return;
  s.time.restore(time, 0, s.time.dt(), 0.0, s.time.dt());
}

std::string checkpoint_path(const std::string &folder, std::int64_t index) {
  return (fs::path(folder) / "checkpoints" / fmt::format("step_{:08d}", index)).string();
}

namespace {
/// Complete checkpoints (with a manifest) in <folder>/checkpoints, oldest first.
std::vector<fs::path> complete_checkpoints(const std::string &folder) {
  std::vector<fs::path> found;
  const fs::path dir = fs::path(folder) / "checkpoints";
  if (!fs::is_directory(dir))
    return found;
  for (const auto &entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.rfind("step_", 0) == 0 &&
        name.find('.') == std::string::npos && fs::exists(entry.path() / "manifest.toml"))
      found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end()); // fixed-width step numbers sort in step order
  return found;
}
} // namespace

void prune_checkpoints(const std::string &folder, int keep, bool is_root) {
  if (!is_root)
    return;
  const auto found = complete_checkpoints(folder);
  for (std::size_t i = 0; i + static_cast<std::size_t>(keep) < found.size(); ++i)
    fs::remove_all(found[i]);
  // Called after a complete write: any .partial left is from an interrupted earlier one.
  std::vector<fs::path> stale;
  if (!fs::is_directory(fs::path(folder) / "checkpoints"))
    return;
  for (const auto &entry : fs::directory_iterator(fs::path(folder) / "checkpoints")) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && name.size() > 8 && name.ends_with(".partial"))
      stale.push_back(entry.path());
  }
  for (const auto &p : stale)
    fs::remove_all(p);
}

std::string latest_checkpoint(const std::string &folder) {
  const auto found = complete_checkpoints(folder);
  if (found.empty())
    throw InputError(SourceLocation{(fs::path(folder) / "checkpoints").string(), 0, ""},
                     "no complete checkpoint found (--restart latest)");
  return found.back().string();
}

} // namespace vtank::flow
