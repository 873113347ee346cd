// Output files of `vtank cfd` (see cfd_outputs.hpp).
#if VTANK_HAS_FLOW && VTANK_HAS_IO
#include "commands/cfd_outputs.hpp"
#include "vtank/core/atomic_file.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>

namespace vtank::apps {

namespace {

std::vector<std::string> residual_columns(bool steady) {
  return {steady ? "iteration" : "step",
          "time",
          "dt",
          "outer_iterations",
          "residual_u",
          "residual_p",
          "continuity",
          "max_courant",
          "linear_iterations_u",
          "linear_iterations_p"};
}

std::vector<std::string> force_columns(const flow::CfdCase &c, bool steady) {
  std::vector<std::string> columns{steady ? "iteration" : "time"};
  for (const auto &f : c.forces) {
    for (const char *part : {"F", "Fp", "Fv", "M", "Mp", "Mv", "C", "CM"}) {
      for (const char *axis : {"x", "y", "z"}) {
        columns.push_back(fmt::format("{}_{}{}", f.name, part, axis));
      }
    }
  }
  return columns;
}

std::vector<std::string> probe_columns(const flow::CfdCase &c, bool steady) {
  std::vector<std::string> columns{steady ? "iteration" : "time"};
  for (const auto &p : c.probes) {
    for (const char *field : {"u", "v", "w", "p"}) {
      columns.push_back(p.name + "_" + field);
    }
  }
  return columns;
}

/// The (time, file) entries of a .pvd collection written by io::PvdSeries (none if absent).
std::vector<std::pair<double, std::string>> read_pvd_entries(const std::filesystem::path &pvd) {
  std::vector<std::pair<double, std::string>> entries;
  std::ifstream in(pvd);
  for (std::string line; std::getline(in, line);) {
    const auto t = line.find("timestep=\"");
    const auto f = line.find("file=\"");
    if (t == std::string::npos || f == std::string::npos) {
      continue;
    }
    const auto f_end = line.find('"', f + 6);
    entries.emplace_back(std::strtod(line.c_str() + t + 10, nullptr),
                         line.substr(f + 6, f_end - f - 6));
  }
  return entries;
}

std::span<const double> flat(const std::vector<Vec3> &v) {
  return {v.empty() ? nullptr : v.front().data(), 3 * v.size()};
}

} // namespace

CfdOutputs::CfdOutputs(const flow::CfdCase &c, const fv::FvMesh &fv, const par::Communicator &comm,
                       std::filesystem::path folder, bool append)
    : case_(&c), fv_(&fv), comm_(comm), folder_(std::move(folder)), steady_(c.is_steady()),
      residuals_((folder_ / "residuals.csv").string(), residual_columns(steady_), comm.is_root(),
                 append) {
  files_.push_back("residuals.csv");
  if (!c.forces.empty()) {
    forces_csv_ = std::make_unique<io::CsvMonitor>(
        (folder_ / "forces.csv").string(), force_columns(c, steady_), comm.is_root(), append);
    files_.push_back("forces.csv");
  }
  if (!c.probes.empty()) {
    std::vector<Vec3> points;
    for (const auto &p : c.probes) {
      points.push_back(flow::to_vec3(p.location));
    }
    probes_.emplace(fv, points, "probes");
    probes_csv_ = std::make_unique<io::CsvMonitor>(
        (folder_ / "probes.csv").string(), probe_columns(c, steady_), comm.is_root(), append);
    files_.push_back("probes.csv");
  }
  for (std::size_t i = 0; i < c.line_samples.size(); ++i) {
    const auto &l = c.line_samples[i];
    lines_.emplace_back(fv,
                        flow::line_points(flow::to_vec3(l.start), flow::to_vec3(l.end), l.n_points),
                        "line_samples[" + std::to_string(i) + "]");
  }
  if (c.output.write_fields) {
    // A restart lists the earlier fields first (continue_monitor_files trimmed the file to the
    // checkpoint), then adds its own.
    const auto earlier = append ? read_pvd_entries(folder_ / "fields.pvd")
                                : std::vector<std::pair<double, std::string>>{};
    pvd_ = std::make_unique<io::PvdSeries>((folder_ / "fields.pvd").string());
    if (comm.is_root()) {
      for (const auto &[t, file] : earlier) {
        pvd_->add(t, file);
      }
    }
  }
}

void CfdOutputs::after_step(const flow::IncompressibleSolver &solver, const flow::StepReport &r,
                            int index) {
  const std::vector<double> row{static_cast<double>(index),
                                r.time,
                                r.dt,
                                static_cast<double>(r.outer_iterations),
                                r.residual_u,
                                r.residual_p,
                                r.continuity,
                                r.max_courant,
                                static_cast<double>(r.linear_iterations_u),
                                static_cast<double>(r.linear_iterations_p)};
  residuals_.row(row);
  if (index % case_->output.monitor_every == 0) {
    monitor(solver, index);
  }
  if (case_->output.fields_every > 0 && index % case_->output.fields_every == 0) {
    write_fields(solver, index);
  }
}

void CfdOutputs::monitor(const flow::IncompressibleSolver &solver, int index) {
  if (index == last_monitored_) {
    return;
  }
  last_monitored_ = index;
  const double x = steady_ ? static_cast<double>(index) : solver.time();
  if (forces_csv_) {
    std::vector<double> row{x};
    forces_.clear();
    for (const auto &entry : case_->forces) {
      const auto settings = entry.settings(case_->fluid.rho());
      ForceRecord record{
          entry.name,
          flow::integrate_forces(solver.velocity(), solver.pressure(), solver.nu(), settings),
          Vec3::Zero(), Vec3::Zero()};
      record.coefficients = flow::force_coefficients(record.result.total(), settings);
      record.moment_coefficients = flow::moment_coefficients(record.result.moment(), settings);
      const auto &f = record.result;
      for (const Vec3 &v : {f.total(), f.pressure, f.viscous, f.moment(), f.moment_pressure,
                            f.moment_viscous, record.coefficients, record.moment_coefficients}) {
        row.insert(row.end(), {v[0], v[1], v[2]});
      }
      forces_.push_back(record);
    }
    forces_csv_->row(row);
  }
  if (probes_) {
    probe_u_ = probes_->sample(solver.velocity());
    probe_p_ = probes_->sample(solver.pressure());
    std::vector<double> row{x};
    for (std::size_t i = 0; i < probe_u_.size(); ++i) {
      row.insert(row.end(), {probe_u_[i][0], probe_u_[i][1], probe_u_[i][2], probe_p_[i]});
    }
    probes_csv_->row(row);
  }
}

void CfdOutputs::write_fields(const flow::IncompressibleSolver &solver, int index) {
  if (!pvd_ || index == last_fields_) {
    return;
  }
  last_fields_ = index;
  const auto &mesh = fv_->mesh();
  const std::string name = fmt::format("fields_{:06d}", index);
  const std::vector<io::CellField> fields{
      {"U", 3, flat(solver.velocity().values())},
      {"p", 1, std::span<const double>(solver.pressure().values())}};
  const std::string written =
      io::write_parallel_vtu(mesh, comm_, (folder_ / name).string(), fields);
  if (comm_.is_root()) {
    pvd_->add(steady_ ? static_cast<double>(index) : solver.time(),
              std::filesystem::path(written).filename().string());
  }
  files_.push_back(std::filesystem::path(written).filename().string());
}

void CfdOutputs::write_line_samples(const flow::IncompressibleSolver &solver) {
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const auto &settings = case_->line_samples[i];
    const auto u = lines_[i].sample(solver.velocity());
    const auto p = lines_[i].sample(solver.pressure());
    std::string text = settings.coordinate;
    for (const auto &field : settings.fields) {
      text += "," + field;
    }
    text += "\n";
    const auto &points = lines_[i].points();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double s = settings.coordinate == "x"   ? points[k][0]
                       : settings.coordinate == "y" ? points[k][1]
                       : settings.coordinate == "z" ? points[k][2]
                                                    : (points[k] - points.front()).norm();
      text += fmt::format("{:.17g}", s);
      for (const auto &field : settings.fields) {
        const double value = field == "u"   ? u[k][0]
                             : field == "v" ? u[k][1]
                             : field == "w" ? u[k][2]
                                            : p[k];
        text += fmt::format(",{:.17g}", value);
      }
      text += "\n";
    }
    if (comm_.is_root()) {
      write_file_atomically(folder_ / (settings.name + ".csv"), text);
    }
    files_.push_back(settings.name + ".csv");
  }
}

void CfdOutputs::finish(const flow::IncompressibleSolver &solver, int index) {
  monitor(solver, index);
  write_fields(solver, index);
  write_line_samples(solver);
  if (pvd_) {
    files_.push_back("fields.pvd");
  }
}

std::vector<std::string> CfdOutputs::files() const { return files_; }

} // namespace vtank::apps
#endif
