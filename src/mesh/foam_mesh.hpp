#pragma once
/// OpenFOAM constant/polyMesh import and export (points, faces, owner, neighbour, boundary,
/// cellZones, faceZones; ASCII or binary, each file optionally gzipped as <name>.gz).
/// Format: OpenFOAM User Guide v1912 §4.2 (file format) and §5.1.2 (polyMesh description).
#include "vtank/mesh/poly_mesh.hpp"

#include <string>
#include <vector>

namespace vtank::mesh {

/// The polyMesh directory of `path`: `path`/constant/polyMesh for a case directory,
/// `path`/polyMesh for a constant directory, or `path` itself when it holds a faces file.
/// Throws InputError naming `path` when none is found.
[[nodiscard]] std::string find_foam_mesh_dir(const std::string &path);

/// Reads the mesh of an OpenFOAM case (or polyMesh) directory. Bad or missing files give an
/// InputError naming the file and line.
[[nodiscard]] PolyMesh read_foam_mesh(const std::string &path);

/// Renumbers internal faces into OpenFOAM's upper-triangular order (turning faces with
/// owner > neighbour round). Returns the old → new face map (-(new + 1) for turned faces), or
/// an empty map when the faces were already in order (arrays untouched).
std::vector<Index> upper_triangular_order(std::vector<Index> &offsets, std::vector<Index> &points,
                                          std::vector<Index> &owner, std::vector<Index> &neighbour);

/// Writes `mesh` as an ASCII polyMesh into directory `poly_mesh_dir` (created if needed).
/// Only owned cells and non-processor patches are written meaningfully (serial meshes).
void write_foam_mesh(const PolyMesh &mesh, const std::string &poly_mesh_dir);

} // namespace vtank::mesh
