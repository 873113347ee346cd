// [mesh] of a CFD case: built-in generators and mesh files; checks of [[boundary]] against the
// mesh's patches.
#include "vtank/core/config/schema_support.hpp"
#include "vtank/core/error.hpp"
#include "vtank/flow/case/cfd_case.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/gmsh_mesh.hpp"
#if __has_include("vtank/mesh/dfg_mesh.hpp")
#include "vtank/mesh/dfg_mesh.hpp"
#define VTANK_FLOW_HAS_DFG_MESH 1
#endif

#include <set>

namespace vtank::flow {

namespace {

/// Consecutive patches [first, first + count) merged into one named patch (the faces, their order
/// and the geometry unchanged).
mesh::PolyMesh merge_patches(mesh::PolyMesh m, std::size_t first, std::size_t count,
                             const std::string &name, const std::string &type) {
  std::vector<mesh::Patch> patches;
  for (std::size_t p = 0; p < m.patches().size(); ++p) {
    if (p == first) {
      mesh::Patch merged{name, type, m.patches()[p].start, 0, -1};
      for (std::size_t q = first; q < first + count; ++q) {
        merged.size += m.patches()[q].size;
      }
      patches.push_back(merged);
    } else if (p < first || p >= first + count) {
      patches.push_back(m.patches()[p]);
    }
  }
  m.set_patches(std::move(patches));
  return m;
}

mesh::PolyMesh renamed(mesh::PolyMesh m, const std::string &from, const std::string &to,
                       const std::string &type) {
  const Index p = m.find_patch(from);
  std::vector<mesh::Patch> patches = m.patches();
  patches[static_cast<std::size_t>(p)].name = to;
  patches[static_cast<std::size_t>(p)].type = type;
  m.set_patches(std::move(patches));
  return m;
}

mesh::CellKind cell_kind(const std::string &name) {
  return name == "prisms"       ? mesh::CellKind::prisms
         : name == "tetrahedra" ? mesh::CellKind::tetrahedra
                                : mesh::CellKind::hexahedra;
}

Index count(double cells) { return static_cast<Index>(cells); }

/// Lid-driven cavity [0, L]² × [0, thickness]: patches lid (y = L), fixedWalls, frontAndBack.
mesh::PolyMesh cavity_mesh(const MeshSettings &s) {
  auto box = mesh::box_mesh(Vec3::Zero(), Vec3(s.length, s.length, s.thickness),
                            {count(s.cells[0]), count(s.cells[1]), 1}, cell_kind(s.cell_kind),
                            {1.0, 1.0, 1.0}, true);
  const Index xmin = box.find_patch("xmin");
  if (xmin < 0 || box.find_patch("xmax") != xmin + 1 || box.find_patch("ymin") != xmin + 2) {
    throw RunError("cavity mesh: unexpected patch order of box_mesh");
  }
  auto walls =
      merge_patches(std::move(box), static_cast<std::size_t>(xmin), 3, "fixedWalls", "wall");
  return renamed(std::move(walls), "ymax", "lid", "wall");
}

} // namespace

mesh::PolyMesh build_case_mesh(const MeshSettings &s) {
  mesh::PolyMesh m;
  if (s.generator == "file") {
    m = mesh::read_mesh(s.file);
  } else if (s.generator == "box") {
    m = mesh::box_mesh(to_vec3(s.lower), to_vec3(s.upper),
                       {count(s.cells[0]), count(s.cells[1]), s.two_d ? 1 : count(s.cells[2])},
                       cell_kind(s.cell_kind), {s.grading[0], s.grading[1], s.grading[2]}, s.two_d);
  } else if (s.generator == "cavity") {
    m = cavity_mesh(s);
  } else if (s.generator == "channel") {
    m = mesh::channel_2d(s.length, s.height, count(s.cells[0]), count(s.cells[1]), s.wall_grading,
                         s.thickness, cell_kind(s.cell_kind));
  } else if (s.generator == "dfg_cylinder") {
#ifdef VTANK_FLOW_HAS_DFG_MESH
    m = mesh::dfg_cylinder_2d(s.level, {s.around, s.radial, s.wake}, s.thickness);
#else
    throw InputError("mesh generator 'dfg_cylinder' is not built into this vtank");
#endif
  } else {
    throw InputError("unknown mesh generator '" + s.generator + "'");
  }
  if (s.distortion > 0.0) {
    m = mesh::distort_mesh(m, s.distortion, 1);
  }
  return m;
}

void check_case_against_mesh(const CfdCase &c, const mesh::PolyMesh &m, const config::Table &root) {
  std::vector<std::string> names;
  std::set<std::string> needed;
  for (const auto &patch : m.patches()) {
    if (patch.type == "processor") {
      continue;
    }
    names.push_back(patch.name);
    if (patch.type != "empty") {
      needed.insert(patch.name);
    }
  }
  std::set<std::string> given;
  const auto *entries = root.get("boundary")->as_array();
  for (std::size_t i = 0; i < c.boundaries.size(); ++i) {
    const auto &b = c.boundaries[i];
    const config::Table entry =
        root.wrap(*entries->get(i)->as_table(), "boundary[" + std::to_string(i) + "]");
    if (m.find_patch(b.patch) < 0) {
      entry.fail("patch", "unknown patch '" + b.patch + "'; the mesh has: " + config::join(names) +
                              config::did_you_mean(b.patch, names));
    }
    if (!needed.contains(b.patch)) {
      entry.fail("patch", "patch '" + b.patch +
                              "' is empty (2-D front/back) and takes no "
                              "condition");
    }
    if (!given.insert(b.patch).second) {
      entry.fail("patch", "patch '" + b.patch + "' has two [[boundary]] entries");
    }
  }
  std::vector<std::string> missing;
  for (const auto &name : needed) {
    if (!given.contains(name)) {
      missing.push_back(name);
    }
  }
  if (!missing.empty()) {
    root.fail("boundary", "no [[boundary]] entry for patch" +
                              std::string(missing.size() > 1 ? "es " : " ") +
                              config::join(missing) + " (every non-empty patch needs one)");
  }
  if (root.contains("forces")) {
    const auto *forces = root.get("forces")->as_array();
    for (std::size_t i = 0; i < c.forces.size(); ++i) {
      const config::Table entry =
          root.wrap(*forces->get(i)->as_table(), "forces[" + std::to_string(i) + "]");
      for (const auto &patch : c.forces[i].patches) {
        if (m.find_patch(patch) < 0) {
          entry.fail("patches", "unknown patch '" + patch + "'; the mesh has: " +
                                    config::join(names) + config::did_you_mean(patch, names));
        }
      }
    }
  }
}

} // namespace vtank::flow
