#pragma once
/// Outputs of `vtank cfd` in the output folder (docs/flow.md): residuals.csv, forces.csv,
/// probes.csv (time histories), <line sample>.csv, fields.pvd + VTU, summary.json.
#include "vtank/flow/case/cfd_case.hpp"
#include "vtank/flow/incompressible_solver.hpp"
#include "vtank/flow/post/probes.hpp"
#include "vtank/io/csv_monitor.hpp"
#include "vtank/io/vtk_writer.hpp"
#include "vtank/par/communicator.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vtank::apps {

/// Forces of the last monitored step, for the summary.
struct ForceRecord {
  std::string name;
  flow::ForceResult result;
  Vec3 coefficients = Vec3::Zero(), moment_coefficients = Vec3::Zero();
};

/// Monitors and field output of one run (collective calls on every rank; rank 0 writes).
class CfdOutputs {
public:
  /// `append`: a restart continues the monitor files in `folder` (see cfd_restart.hpp).
  CfdOutputs(const flow::CfdCase &c, const fv::FvMesh &fv, const par::Communicator &comm,
             std::filesystem::path folder, bool append = false);

  /// After each step/iteration `index` (1-based): residual row; forces/probes every
  /// monitor_every; fields every fields_every.
  void after_step(const flow::IncompressibleSolver &solver, const flow::StepReport &report,
                  int index);
  /// At the end: final fields, line samples, the last forces/probes row.
  void finish(const flow::IncompressibleSolver &solver, int index);

  [[nodiscard]] const std::vector<ForceRecord> &last_forces() const { return forces_; }
  [[nodiscard]] const std::vector<Vec3> &last_probe_velocity() const { return probe_u_; }
  [[nodiscard]] const std::vector<double> &last_probe_pressure() const { return probe_p_; }
  /// The output files written so far (names relative to the folder).
  [[nodiscard]] std::vector<std::string> files() const;

private:
  void monitor(const flow::IncompressibleSolver &solver, int index);
  void write_fields(const flow::IncompressibleSolver &solver, int index);
  void write_line_samples(const flow::IncompressibleSolver &solver);

  const flow::CfdCase *case_;
  const fv::FvMesh *fv_;
  par::Communicator comm_;
  std::filesystem::path folder_;
  bool steady_;
  io::CsvMonitor residuals_;
  std::unique_ptr<io::CsvMonitor> forces_csv_, probes_csv_;
  std::optional<flow::PointLocator> probes_;
  std::vector<flow::PointLocator> lines_;
  std::unique_ptr<io::PvdSeries> pvd_;
  int last_monitored_ = -1, last_fields_ = -1;
  std::vector<ForceRecord> forces_;
  std::vector<Vec3> probe_u_;
  std::vector<double> probe_p_;
  std::vector<std::string> files_;
};

} // namespace vtank::apps
