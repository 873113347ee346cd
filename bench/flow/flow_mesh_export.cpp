// Writes vtank's generated benchmark meshes as OpenFOAM polyMesh directories, so that OpenFOAM
// runs on exactly the cells vtank uses, and prints their quality figures (compare checkMesh).
//   flow_mesh_export dfg LEVEL CASE_DIR [DEPTH=0.1 [AROUND RADIAL WAKE]]   DFG 2-D channel
//   flow_mesh_export extrude FOAM_CASE LAYERS DEPTH CASE_DIR   2-D OpenFOAM mesh → 3-D layers
#include "vtank/core/error.hpp"
#include "vtank/mesh/dfg_mesh.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/mesh/mesh_quality.hpp"

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char **argv) {
  using namespace vtank::mesh;
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    PolyMesh mesh;
    std::string out;
    if (mode == "dfg" && argc >= 4) {
      DfgRefinement refinement;
      if (argc >= 8)
        refinement = {std::stod(argv[5]), std::stod(argv[6]), std::stod(argv[7])};
      mesh = dfg_cylinder_2d(std::stoi(argv[2]), refinement, argc > 4 ? std::stod(argv[4]) : 0.1);
      out = argv[3];
    } else if (mode == "extrude" && argc >= 6) {
      mesh = extrude_2d(read_foam_mesh(argv[2]), std::stoi(argv[3]), std::stod(argv[4]));
      out = argv[5];
    } else {
      std::fprintf(stderr,
                   "usage: flow_mesh_export dfg LEVEL CASE_DIR [DEPTH [AROUND RADIAL WAKE]]\n"
                   "       flow_mesh_export extrude FOAM_CASE LAYERS DEPTH CASE_DIR\n");
      return 2;
    }
    write_foam_mesh(mesh, out + "/constant/polyMesh");
    std::printf("%s", format_quality_report(check_mesh_quality(mesh)).c_str());
    return 0;
  } catch (const vtank::InputError &e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
