// Mapped start from another run's checkpoint (mapped_start.hpp).
#include "vtank/flow/restart/mapped_start.hpp"

#include "vtank/core/config/document.hpp"
#include "vtank/core/error.hpp"
#include "vtank/flow/case/cfd_case.hpp"
#include "vtank/flow/case/cfd_schema.hpp"
#include "vtank/flow/restart/field_mapping.hpp"
#include "vtank/flow/restart/solver_checkpoint.hpp"

#include <filesystem>

namespace vtank::flow {

MappedStartReport map_checkpoint(const std::string &checkpoint_dir, IncompressibleSolver &solver,
                                 bool source_time) {
  const CheckpointFields source = read_checkpoint_fields(checkpoint_dir);
  const std::string manifest = (std::filesystem::path(checkpoint_dir) / "manifest.toml").string();
  if (source.info.mesh_table.empty())
    throw InputError(SourceLocation{manifest, 0, "mesh"},
                     "the checkpoint has no [mesh] table (needed to map its fields)");
  const auto doc = config::Document::parse_string(source.info.mesh_table, manifest);
  const MeshSettings settings = detail::mesh_schema().parse(doc.root().table("mesh"));
  const mesh::PolyMesh source_mesh = build_case_mesh(settings);
  if (static_cast<std::size_t>(source_mesh.n_cells()) != source.u.size())
    throw InputError(SourceLocation{manifest, 0, "mesh"},
                     "the [mesh] table builds " + std::to_string(source_mesh.n_cells()) +
                         " cells; the checkpoint holds " + std::to_string(source.u.size()));
  const auto &m = solver.fv_mesh().mesh();
  std::vector<Vec3> targets(static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c)
    targets[static_cast<std::size_t>(c)] = m.cell_centre(c);
  const FieldMapper mapper(source_mesh, targets);
  const auto u = mapper.map(std::span<const Vec3>(source.u));
  const auto p = mapper.map(std::span<const double>(source.p));
  std::copy(u.begin(), u.end(), solver.velocity().values().begin());
  std::copy(p.begin(), p.end(), solver.pressure().values().begin());
  if (source_time)
    set_start_time(solver, source.info.time);
  solver.initialise_fluxes();
  const auto &comm = m.halo().comm();
  MappedStartReport r;
  r.source_cells = source_mesh.n_cells();
  r.target_cells = comm.sum(static_cast<std::int64_t>(m.n_cells()));
  r.outside = comm.sum(mapper.n_outside());
  r.max_outside_distance = comm.max(mapper.max_outside_distance());
  r.source_time = source.info.time;
  r.source_step = source.info.step;
  return r;
}

} // namespace vtank::flow
