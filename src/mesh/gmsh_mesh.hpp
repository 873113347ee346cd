#pragma once
/// Gmsh MSH 4.1 import (ASCII and binary) and export (ASCII). Format: Gmsh reference manual
/// §9.1 "MSH file format" (version 4.1).
///
/// Import: 3-D elements (tetrahedra, hexahedra, prisms, pyramids; first order) become cells,
/// their physical volumes cell zones; 2-D elements (triangles, quadrangles) of physical
/// surfaces name the boundary patches. Patch types follow the physical name: containing "wall" →
/// wall, "symmetry" → symmetryPlane, "empty" or "frontAndBack" → empty, else patch. Boundary
/// faces without a physical surface go to "defaultFaces" (wall). Inverted elements are
/// re-ordered. Nodes not used by any 3-D element are dropped.
#include "vtank/mesh/poly_mesh.hpp"

#include <string>

namespace vtank::mesh {

/// Reads a .msh file (format 4.1). Errors name the file, the line (ASCII) and the section.
[[nodiscard]] PolyMesh read_gmsh(const std::string &path);
/// Parses MSH 4.1 text or bytes already in memory (`name` appears in messages).
[[nodiscard]] PolyMesh parse_gmsh(const std::string &content, const std::string &name);

/// Writes an ASCII MSH 4.1 file: one volume entity per cell zone (else one "fluid" volume) and
/// one physical surface per patch. Throws InputError for polyhedral cells (MSH has none).
void write_gmsh(const PolyMesh &mesh, const std::string &path);

/// Reads a mesh by kind of path: an OpenFOAM case or polyMesh directory, or a .msh file.
[[nodiscard]] PolyMesh read_mesh(const std::string &path);

} // namespace vtank::mesh
