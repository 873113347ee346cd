// Declared grammar of CFD case files (see cfd_case.hpp).
#include "vtank/flow/case/cfd_schema.hpp"

#include "vtank/core/config/schema_support.hpp"

namespace vtank::flow::detail {

namespace {

/// Fails when `table` holds any of `keys` (keys that the chosen variant does not read).
void forbid(const config::Table &table, const std::vector<std::string> &keys,
            const std::string &why) {
  for (const auto &key : keys) {
    if (table.contains(key)) {
      table.fail(key, "key '" + key + "' is not used " + why);
    }
  }
}

void require(const config::Table &table, const std::vector<std::string> &keys,
             const std::string &why) {
  for (const auto &key : keys) {
    if (!table.contains(key)) {
      table.fail("", "missing required key '" + key + "' " + why);
    }
  }
}

} // namespace

config::Schema<MeshSettings> mesh_schema() {
  using M = MeshSettings;
  config::Schema<M> s("mesh", "The mesh: a built-in generator or a mesh file");
  s.text("generator", &M::generator)
      .one_of({"box", "channel", "cavity", "dfg_cylinder", "file"})
      .defaults("file")
      .doc("box: [lower, upper] with patches xmin..zmax; channel: 2-D plane channel (inlet, "
           "outlet, bottomWall, topWall); cavity: square [0, length]² with patches lid, "
           "fixedWalls; dfg_cylinder: Schäfer & Turek 2-D benchmark channel (inlet, outlet, "
           "walls, cylinder); file: read `file`. 2-D meshes are one cell thick with an empty "
           "patch frontAndBack");
  s.text("file", &M::file)
      .defaults("")
      .doc("OpenFOAM case or polyMesh folder, or Gmsh .msh, relative to the case file");
  s.numbers("lower", &M::lower)
      .size(3)
      .unit("m")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("box: corner");
  s.numbers("upper", &M::upper)
      .size(3)
      .unit("m")
      .defaults(std::vector<double>{1.0, 1.0, 0.1})
      .doc("box: corner");
  s.numbers("cells", &M::cells)
      .size(3)
      .at_least(1)
      .defaults(std::vector<double>{16.0, 16.0, 1.0})
      .doc("cells along x, y, z (box, cavity, channel; z unused by 2-D generators)");
  s.numbers("grading", &M::grading)
      .size(3)
      .positive()
      .defaults(std::vector<double>{1.0, 1.0, 1.0})
      .doc("box: last/first cell size along x, y, z (blockMesh simpleGrading)");
  s.boolean("two_d", &M::two_d)
      .defaults(true)
      .doc("box: z faces form the empty patch "
           "frontAndBack");
  s.number("length", &M::length)
      .unit("m")
      .positive()
      .defaults(1.0)
      .doc("cavity side, "
           "channel length");
  s.number("height", &M::height).unit("m").positive().defaults(1.0).doc("channel height");
  s.number("thickness", &M::thickness)
      .unit("m")
      .positive()
      .defaults(0.1)
      .doc("cavity/channel/dfg_cylinder: thickness (depth) of the 2-D slab");
  s.number("wall_grading", &M::wall_grading)
      .positive()
      .defaults(1.0)
      .doc("channel: centre/wall cell size");
  s.integer("level", &M::level)
      .range(0, 6)
      .defaults(0)
      .doc("dfg_cylinder: refinement level "
           "(cells double per direction)");
  s.number("around", &M::around)
      .range(0.0625, 16.0)
      .defaults(1.0)
      .doc("dfg_cylinder: factor on the cells around the cylinder and along the wake's core rows "
           "(mesh::DfgRefinement)");
  s.number("radial", &M::radial)
      .range(0.0625, 16.0)
      .defaults(1.0)
      .doc("dfg_cylinder: factor on the cells across the O-grid ring");
  s.number("wake", &M::wake)
      .range(0.0625, 16.0)
      .defaults(1.0)
      .doc("dfg_cylinder: factor on the streamwise cells downstream of the cylinder");
  s.text("cell_kind", &M::cell_kind)
      .one_of({"hexahedra", "prisms", "tetrahedra"})
      .defaults("hexahedra")
      .doc("box/cavity/channel: split each hexahedron into prisms or tetrahedra");
  s.number("distortion", &M::distortion)
      .range(0.0, 0.3)
      .defaults(0.0)
      .doc("random interior point motion as a fraction of the local edge length (tests)");
  s.check([](const M &m, const config::Table &t) {
    const std::string why = "by generator '" + m.generator + "'";
    const std::vector<std::string> box{"lower", "upper", "grading", "two_d"};
    const std::vector<std::string> sizes{"length", "height", "thickness"};
    if (m.generator == "file") {
      require(t, {"file"}, "(generator = \"file\" reads a mesh file)");
      forbid(t,
             {"lower", "upper", "grading", "two_d", "cells", "length", "height", "thickness",
              "wall_grading", "level", "cell_kind", "around", "radial", "wake"},
             why);
    } else {
      forbid(t, {"file"}, why);
    }
    if (m.generator == "box") {
      forbid(t,
             {"length", "height", "thickness", "wall_grading", "level", "around", "radial", "wake"},
             why);
    } else if (m.generator == "cavity") {
      forbid(t,
             {"lower", "upper", "grading", "two_d", "height", "wall_grading", "level", "around",
              "radial", "wake"},
             why);
    } else if (m.generator == "channel") {
      forbid(t, {"lower", "upper", "grading", "two_d", "level", "around", "radial", "wake"}, why);
    } else if (m.generator == "dfg_cylinder") {
      forbid(t,
             {"lower", "upper", "grading", "two_d", "cells", "length", "height", "wall_grading",
              "cell_kind"},
             why);
    }
    for (std::size_t k = 0; k < 3; ++k) {
      if (m.cells[k] != static_cast<double>(static_cast<long>(m.cells[k]))) {
        t.fail("cells", "cell counts must be whole numbers");
      }
      if (m.generator == "box" && m.upper[k] <= m.lower[k]) {
        t.fail("upper", "upper must exceed lower in every direction");
      }
    }
  });
  return s;
}

config::Schema<FluidSettings> fluid_schema() {
  using F = FluidSettings;
  config::Schema<F> s("fluid", "Newtonian fluid: give nu, or viscosity and density, or Re with "
                               "reference_velocity and reference_length (ν = U L / Re)");
  s.number("nu", &F::nu).unit("m^2/s").positive().doc("kinematic viscosity");
  s.number("density", &F::density)
      .unit("kg/m^3")
      .positive()
      .doc("density ρ for dimensional forces (absent: forces per unit density)");
  s.number("viscosity", &F::viscosity).unit("Pa s").positive().doc("dynamic viscosity μ");
  s.number("Re", &F::Re).positive().doc("Reynolds number U L / ν");
  s.number("reference_velocity", &F::reference_velocity).unit("m/s").positive().doc("U of Re");
  s.number("reference_length", &F::reference_length).unit("m").positive().doc("L of Re");
  s.check([](const F &f, const config::Table &t) {
    const int given = (f.nu ? 1 : 0) + (f.viscosity ? 1 : 0) + (f.Re ? 1 : 0);
    if (given != 1) {
      t.fail("", "give exactly one of nu, viscosity (with density) or Re (with "
                 "reference_velocity and reference_length)");
    }
    if (f.viscosity && !f.density) {
      t.fail("viscosity", "a dynamic viscosity needs the density");
    }
    if (f.Re && (!f.reference_velocity || !f.reference_length)) {
      t.fail("Re", "Re needs reference_velocity and reference_length");
    }
    if (!f.Re && (f.reference_velocity || f.reference_length)) {
      t.fail(f.reference_velocity ? "reference_velocity" : "reference_length",
             "reference values are only used with Re");
    }
  });
  return s;
}

config::Schema<BoundarySettings> boundary_schema() {
  using B = BoundarySettings;
  config::Schema<B> s("boundary", "Condition of one patch (velocity and pressure together)");
  s.text("patch", &B::patch).doc("patch name of the mesh");
  s.text("type", &B::type).one_of(flow_boundary_type_names()).doc("kind of boundary");
  s.numbers("velocity", &B::velocity)
      .size(3)
      .unit("m/s")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("velocity_inlet: inflow velocity (parabolic: the peak); far_field: u∞");
  s.text("profile", &B::profile)
      .one_of({"uniform", "parabolic"})
      .defaults("uniform")
      .doc("velocity_inlet: parabolic u = velocity · 4 s (1 − s), s ∈ [0, 1] across "
           "profile_range along profile_axis");
  s.text("profile_axis", &B::profile_axis)
      .one_of({"x", "y", "z"})
      .defaults("y")
      .doc("parabolic: coordinate across the inlet");
  s.numbers("profile_range", &B::profile_range)
      .size(2)
      .unit("m")
      .defaults(std::vector<double>{0.0, 1.0})
      .doc("parabolic: coordinates where the profile is zero");
  s.number("pressure", &B::pressure)
      .unit("m^2/s^2")
      .defaults(0.0)
      .doc("pressure_outlet, far_field: kinematic pressure p/ρ");
  s.numbers("translation", &B::translation)
      .size(3)
      .unit("m/s")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("no_slip_wall: velocity of the wall (e.g. a cavity lid)");
  s.numbers("angular_velocity", &B::angular_velocity)
      .size(3)
      .unit("rad/s")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("no_slip_wall: rotation rate about centre");
  s.numbers("centre", &B::centre)
      .size(3)
      .unit("m")
      .defaults(std::vector<double>{0.0, 0.0, 0.0})
      .doc("no_slip_wall: centre of rotation");
  s.check([](const B &b, const config::Table &t) {
    const std::string why = "by boundary type '" + b.type + "'";
    const std::vector<std::string> inlet{"profile", "profile_axis", "profile_range"};
    const std::vector<std::string> wall{"translation", "angular_velocity", "centre"};
    if (b.type != "velocity_inlet") {
      forbid(t, inlet, why);
    }
    if (b.type != "velocity_inlet" && b.type != "far_field") {
      forbid(t, {"velocity"}, why);
    }
    if (b.type != "pressure_outlet" && b.type != "far_field") {
      forbid(t, {"pressure"}, why);
    }
    if (b.type != "no_slip_wall") {
      forbid(t, wall, why);
    }
    if (b.type == "velocity_inlet" || b.type == "far_field") {
      require(t, {"velocity"}, "(a " + b.type + " needs its velocity)");
    }
    if (b.profile_range[1] <= b.profile_range[0]) {
      t.fail("profile_range", "the second coordinate must exceed the first");
    }
  });
  return s;
}

} // namespace vtank::flow::detail
