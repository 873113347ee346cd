#pragma once
/// A CFD case file (`vtank cfd CASE`): the declared grammar of [mesh], [fluid], [[boundary]],
/// [solver], [solvers.U|p], [initial], [output], [[forces]], [[probes]], [[line_samples]] and
/// the typed settings it parses into. `vtank doc cfd` prints the reference. A minimal case:
/// ```toml
/// format_version = 1
/// [mesh]
/// generator = "cavity"
/// cells = [32, 32, 1]
/// [fluid]
/// nu = 0.01
/// [[boundary]]
/// patch = "lid"
/// type = "no_slip_wall"
/// translation = [1.0, 0.0, 0.0]
/// [[boundary]]
/// patch = "fixedWalls"
/// type = "no_slip_wall"
/// ```
#include "vtank/core/config/document.hpp"
#include "vtank/flow/incompressible_solver.hpp"
#include "vtank/flow/post/forces.hpp"
#include "vtank/mesh/poly_mesh.hpp"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace vtank::flow {

/// [mesh]: a built-in generator or a mesh file.
struct MeshSettings {
  std::string generator = "file";   ///< box | channel | cavity | dfg_cylinder | file
  std::string file;                 ///< OpenFOAM case/polyMesh folder or Gmsh .msh (absolute)
  std::vector<double> lower, upper; ///< box corners [m]
  std::vector<double> cells;        ///< cells per direction (box, cavity, channel: x, y, -)
  std::vector<double> grading;      ///< box: last/first cell size per direction
  bool two_d = true;                ///< box: z faces become one "empty" patch frontAndBack
  double length = 1.0, height = 1.0, thickness = 0.1; ///< cavity/channel size [m]
  double wall_grading = 1.0;                          ///< channel: centre/wall cell size
  int level = 0;                                      ///< dfg_cylinder refinement level
  /// dfg_cylinder: cell-count factors around the cylinder, across the ring, along the wake
  double around = 1.0, radial = 1.0, wake = 1.0;
  std::string cell_kind = "hexahedra"; ///< hexahedra | prisms | tetrahedra
  double distortion = 0.0; ///< random interior point motion (fraction of the edge length)
};

/// [fluid]: kinematic viscosity from nu, viscosity/density or Re = U L / ν.
struct FluidSettings {
  std::optional<double> nu, density, viscosity, Re, reference_velocity, reference_length;
  /// The kinematic viscosity these settings give [m²/s].
  [[nodiscard]] double kinematic_viscosity() const;
  /// ρ [kg/m³] for dimensional forces (1 when not given: forces per unit density).
  [[nodiscard]] double rho() const { return density.value_or(1.0); }
};

/// One [[boundary]] entry.
struct BoundarySettings {
  std::string patch, type;
  std::vector<double> velocity, translation, angular_velocity, centre;
  std::string profile = "uniform"; ///< uniform | parabolic
  std::string profile_axis = "y";
  std::vector<double> profile_range;
  double pressure = 0.0;
  std::string location; ///< "file:line" of the entry, for messages
};

/// [solver]: the algorithm, the run control and the discretisation (see SolverSettings).
struct RunSettings {
  std::string algorithm = "simple"; ///< simple | simplec | piso | pimple
  double end_time = 0.0;            ///< transient: simulated time [s]
  int max_iterations = 0;           ///< steady: iteration cap
  double tolerance = 0.0;           ///< steady: stop when residual_u and residual_p are below
  std::string time_scheme;
  double dt = 0.0, max_courant = 0.0, max_dt = 0.0;
  int n_outer = 1, n_correctors = 2, n_nonorth_correctors = 0;
  double outer_tolerance = 0.0, relax_u = 0.0, relax_p = 0.0;
  double simplec_floor = 0.05;   ///< SolverSettings::simplec_floor
  int anderson_depth = 0;        ///< SolverSettings::anderson_depth
  double anderson_damping = 1.0; ///< SolverSettings::anderson_damping
  int anderson_start = 1;        ///< SolverSettings::anderson_start
  std::string convection, gradient, laplacian;
  std::vector<double> reference_point;
  double reference_pressure = 0.0;
  linalg::SolverOptions momentum_solver, pressure_solver; ///< from [solvers.U], [solvers.p]
  /// The solver's settings.
  [[nodiscard]] SolverSettings solver_settings() const;
};

/// [initial]: uniform initial fields, or fields mapped from another run's checkpoint.
struct InitialSettings {
  std::vector<double> velocity;
  double pressure = 0.0;
  std::string map_from;            ///< checkpoint directory (absolute; empty: uniform fields)
  std::string map_time = "source"; ///< source | zero: start time of a mapped start
};

/// [output].
struct OutputSettings {
  int fields_every = 0;  ///< write VTU fields every N steps/iterations (0: final only)
  int monitor_every = 1; ///< forces/probes rows every N steps/iterations
  int log_every = 10;    ///< progress line every N steps/iterations
  bool write_fields = true;
  int checkpoint_every = 0; ///< checkpoint every N steps/iterations (0: none but the final)
  bool checkpoint_at_end = true;
};

/// One [[forces]] entry.
struct ForceEntry {
  std::string name;
  std::vector<std::string> patches;
  std::vector<double> centre;
  double reference_velocity = 1.0, reference_area = 1.0, reference_length = 1.0;
  /// The post-processing settings with the fluid density ρ [kg/m³].
  [[nodiscard]] ForceSettings settings(double density) const;
};

/// One [[probes]] entry.
struct ProbeSettings {
  std::string name;
  std::vector<double> location;
};

/// One [[line_samples]] entry: `n_points` between `start` and `end`, CSV columns
/// `coordinate` then the `fields` (u, v, w, p).
struct LineSampleSettings {
  std::string name;
  std::vector<double> start, end;
  int n_points = 0;
  std::string coordinate = "distance"; ///< x | y | z | distance
  std::vector<std::string> fields;
};

/// A whole CFD case.
struct CfdCase {
  int format_version = 1;
  std::string title;
  MeshSettings mesh;
  FluidSettings fluid;
  std::vector<BoundarySettings> boundaries;
  RunSettings run;
  InitialSettings initial;
  OutputSettings output;
  std::vector<ForceEntry> forces;
  std::vector<ProbeSettings> probes;
  std::vector<LineSampleSettings> line_samples;
  /// True for SIMPLE/SIMPLEC.
  [[nodiscard]] bool is_steady() const {
    return run.algorithm == "simple" || run.algorithm == "simplec";
  }
};

/// Parses and validates a case (InputError with file:line:key). `resolved` receives the case
/// with every default filled in.
[[nodiscard]] CfdCase parse_cfd_case(const config::Table &root, toml::table *resolved = nullptr);

/// Builds the global mesh of [mesh] (every rank builds or reads the whole mesh).
[[nodiscard]] mesh::PolyMesh build_case_mesh(const MeshSettings &settings);

/// Checks the case against its mesh: every [[boundary]] names an existing patch once, every
/// non-empty patch has a boundary, forces name existing patches. InputError at the key.
void check_case_against_mesh(const CfdCase &c, const mesh::PolyMesh &mesh,
                             const config::Table &root);

/// The FlowBoundary list of the solver.
[[nodiscard]] std::vector<FlowBoundary> flow_boundaries(const CfdCase &c);

/// Writes the Markdown reference of CFD case files.
void write_cfd_reference(std::ostream &out);

/// Vec3 of a 3-vector setting (zero when empty).
[[nodiscard]] Vec3 to_vec3(const std::vector<double> &v);

} // namespace vtank::flow
