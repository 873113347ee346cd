#pragma once
/// VTK XML output for ParaView: UnstructuredGrid pieces (.vtu, one per rank), the parallel
/// header (.pvtu) and a time series (.pvd). Format: "VTK File Formats", VTK User's Guide 11th
/// ed. (Kitware), XML formats; data arrays base64-encoded binary with a UInt64 size header.
/// Standard cells are written as VTK_TETRA/PYRAMID/WEDGE/HEXAHEDRON, others as VTK_POLYHEDRON.
#include "vtank/mesh/poly_mesh.hpp"
#include "vtank/par/communicator.hpp"

#include <span>
#include <string>
#include <vector>

namespace vtank::io {

/// A cell field to write: `n_components` doubles per cell (1 scalar, 3 vector, 9 tensor),
/// at least n_cells() × n_components values (halo values after them are ignored).
struct CellField {
  std::string name;
  int n_components = 1;
  std::span<const double> values;
};

/// Writes this rank's owned cells to `path` (.vtu) with the fields, plus the cell data
/// "rank" and "global_cell". Throws RunError when the file cannot be written.
void write_vtu(const mesh::PolyMesh &mesh, const std::string &path,
               const std::vector<CellField> &fields, int rank = 0);

/// Parallel output of one time: every rank writes `<base>_<rank>.vtu` next to `<base>.pvtu`,
/// which rank 0 writes (collective). Returns the .pvtu path (the .vtu path when serial).
std::string write_parallel_vtu(const mesh::PolyMesh &mesh, const par::Communicator &comm,
                               const std::string &base, const std::vector<CellField> &fields);

/// A face field on the boundary faces of the written patches, in patch order then face order
/// (`n_components` doubles per face).
struct FaceField {
  std::string name;
  int n_components = 1;
  std::span<const double> values;
};

/// Writes the faces of the named patches (all non-processor patches when `patches` is empty) as
/// VTK PolyData polygons (.vtp) with the face fields and the cell data "patch" (index into
/// mesh.patches()). Throws InputError for an unknown patch name.
void write_patch_vtp(const mesh::PolyMesh &mesh, const std::string &path,
                     const std::vector<std::string> &patches, const std::vector<FaceField> &fields);

/// A ParaView time series (.pvd) rewritten atomically after each added time (rank 0 only).
class PvdSeries {
public:
  explicit PvdSeries(std::string path) : path_(std::move(path)) {}
  /// Adds a dataset (path relative to the .pvd's folder or absolute) at time `t` [s].
  void add(double t, const std::string &dataset);
  [[nodiscard]] const std::string &path() const { return path_; }

private:
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

/// Base64 of `bytes` (RFC 4648), used for the binary data arrays.
[[nodiscard]] std::string base64(std::span<const unsigned char> bytes);

/// Writes `content` to `path` atomically: a temporary file in the same folder, flushed and
/// renamed over `path`. Throws RunError on failure.
void write_file_atomically(const std::string &path, const std::string &content);

} // namespace vtank::io
