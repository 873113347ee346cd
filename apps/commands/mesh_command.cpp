// `vtank mesh check PATH` and `vtank mesh convert IN OUT` (CFD core; docs/mesh.md).
#include "commands/commands.hpp"

#if VTANK_HAS_MESH
#include "vtank/core/error.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/mesh/gmsh_mesh.hpp"
#include "vtank/mesh/mesh_quality.hpp"
#if VTANK_HAS_IO
#include "vtank/io/vtk_writer.hpp"
#endif

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace vtank::apps {
namespace {

struct MeshOptions {
  std::string check_path;
  std::string input;
  std::string output;
};

int check(const std::string &path) {
  const mesh::PolyMesh m = mesh::read_mesh(path);
  const auto report = mesh::check_mesh_quality(m);
  std::fputs(mesh::format_quality_report(report).c_str(), stdout);
  if (!report.ok()) {
    throw InputError(SourceLocation{path, 0, ""},
                     "mesh has " + std::to_string(report.errors.size()) + " error(s)");
  }
  return 0;
}

int convert(const std::string &in, const std::string &out) {
  const mesh::PolyMesh m = mesh::read_mesh(in);
  const std::filesystem::path p(out);
  const std::string ext = p.extension().string();
  if (ext == ".msh") {
    mesh::write_gmsh(m, out);
  } else if (ext == ".vtu") {
#if VTANK_HAS_IO
    io::write_vtu(m, out, {});
#else
    throw InputError(SourceLocation{out, 0, ""}, "VTK output needs the io layer");
#endif
  } else if (ext.empty()) {
    mesh::write_foam_mesh(m, (p / "constant" / "polyMesh").string());
  } else {
    throw InputError(SourceLocation{out, 0, ""},
                     "unknown output format '" + ext +
                         "' (an OpenFOAM case directory without extension, .msh or .vtu)");
  }
  std::printf("wrote %s: %d cells, %d faces, %zu patches\n", out.c_str(), m.n_cells(), m.n_faces(),
              m.patches().size());
  return 0;
}

} // namespace

void add_mesh_command(CLI::App &app, Action &action) {
  auto options = std::make_shared<MeshOptions>();
  CLI::App *mesh_cmd = app.add_subcommand("mesh", "Check and convert CFD meshes");
  mesh_cmd->require_subcommand(1);
  CLI::App *check_cmd = mesh_cmd->add_subcommand(
      "check", "Mesh statistics and quality (checkMesh figures); exit 2 if the mesh is unusable");
  check_cmd
      ->add_option("PATH", options->check_path,
                   "OpenFOAM case or polyMesh directory, or Gmsh .msh file")
      ->required();
  check_cmd->callback(
      [options, &action] { action = [options] { return check(options->check_path); }; });
  CLI::App *convert_cmd = mesh_cmd->add_subcommand(
      "convert", "Convert between OpenFOAM (directory), Gmsh (.msh) and VTK (.vtu, output only)");
  convert_cmd->add_option("IN", options->input, "OpenFOAM case directory or .msh file")->required();
  convert_cmd
      ->add_option("OUT", options->output,
                   "OpenFOAM case directory (no extension), .msh or .vtu file")
      ->required();
  convert_cmd->callback([options, &action] {
    action = [options] { return convert(options->input, options->output); };
  });
}

} // namespace vtank::apps
#endif
