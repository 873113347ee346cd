#pragma once
/// Recognition of standard cell shapes in a polyhedral mesh (for formats with element types).
#include "vtank/mesh/mesh_builder.hpp"
#include "vtank/mesh/poly_mesh.hpp"

#include <vector>

namespace vtank::mesh {

/// If owned cell c is a tetrahedron, pyramid, prism or hexahedron (by its faces' point counts
/// and topology), sets its shape and its nodes in Gmsh order (see CellShape) and returns true;
/// returns false for other polyhedra.
bool standard_cell(const PolyMesh &mesh, Index c, CellShape &shape, std::vector<Index> &nodes);

} // namespace vtank::mesh
