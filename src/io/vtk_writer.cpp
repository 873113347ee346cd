#include "vtank/io/vtk_writer.hpp"

#include "vtank/core/error.hpp"
#include "vtank/mesh/cell_shape.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace vtank::io {
namespace {

// Base64 of a UInt64 byte-count header followed by the data (VTK "binary" inline format).
template <class T> std::string encoded(const std::vector<T> &data) {
  std::vector<unsigned char> bytes(8 + data.size() * sizeof(T));
  const std::uint64_t n = data.size() * sizeof(T);
  std::memcpy(bytes.data(), &n, 8);
  if (!data.empty()) {
    std::memcpy(bytes.data() + 8, data.data(), n);
  }
  return base64(bytes);
}

template <class T>
void array(std::ostream &out, const char *type, const std::string &name, int components,
           const std::vector<T> &data) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
      << components << "\" format=\"binary\">\n          " << encoded(data)
      << "\n        </DataArray>\n";
}

unsigned char vtk_type(mesh::CellShape shape) {
  switch (shape) {
  case mesh::CellShape::tetrahedron:
    return 10;
  case mesh::CellShape::pyramid:
    return 14;
  case mesh::CellShape::prism:
    return 13;
  case mesh::CellShape::hexahedron:
    return 12;
  }
  return 42;
}

} // namespace

std::string base64(std::span<const unsigned char> bytes) {
  static const char *table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned{bytes[i]} << 16U) | (unsigned{bytes[i + 1]} << 8U) | bytes[i + 2];
    out += table[(v >> 18U) & 63U];
    out += table[(v >> 12U) & 63U];
    out += table[(v >> 6U) & 63U];
    out += table[v & 63U];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = (unsigned{bytes[i]} << 16U) | (two ? unsigned{bytes[i + 1]} << 8U : 0U);
    out += table[(v >> 18U) & 63U];
    out += table[(v >> 12U) & 63U];
    out += two ? table[(v >> 6U) & 63U] : '=';
    out += '=';
  }
  return out;
}

void write_file_atomically(const std::string &path, const std::string &content) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::FILE *f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) {
      throw RunError("cannot write " + path);
    }
    const bool ok =
        std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
    std::fclose(f);
    if (!ok) {
      std::remove(tmp.c_str());
      throw RunError("cannot write " + path + " (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw RunError("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

void write_vtu(const mesh::PolyMesh &mesh, const std::string &path,
               const std::vector<CellField> &fields, int rank) {
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  std::vector<double> points;
  points.reserve(3 * static_cast<std::size_t>(mesh.n_points()));
  for (const auto &x : mesh.points()) {
    points.insert(points.end(), {x.x(), x.y(), x.z()});
  }
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  std::vector<unsigned char> types;
  std::vector<std::int64_t> faces;
  std::vector<std::int64_t> face_offsets;
  bool any_polyhedron = false;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    mesh::CellShape shape{};
    std::vector<Index> nodes;
    if (mesh::standard_cell(mesh, c, shape, nodes)) {
      if (shape == mesh::CellShape::prism) { // VTK's wedge base triangle points away from the top
        nodes = {nodes[0], nodes[2], nodes[1], nodes[3], nodes[5], nodes[4]};
      }
      connectivity.insert(connectivity.end(), nodes.begin(), nodes.end());
      types.push_back(vtk_type(shape));
      face_offsets.push_back(-1);
    } else {
      any_polyhedron = true;
      std::vector<Index> unique;
      faces.push_back(static_cast<std::int64_t>(mesh.cell_faces(c).size()));
      for (Index f : mesh.cell_faces(c)) {
        const auto pts = mesh.face_points(f);
        faces.push_back(static_cast<std::int64_t>(pts.size()));
        const bool reverse = mesh.owner(f) != c; // VTK wants outward faces
        for (std::size_t k = 0; k < pts.size(); ++k) {
          const Index p = reverse ? pts[pts.size() - 1 - k] : pts[k];
          faces.push_back(p);
          if (std::find(unique.begin(), unique.end(), p) == unique.end()) {
            unique.push_back(p);
          }
        }
      }
      connectivity.insert(connectivity.end(), unique.begin(), unique.end());
      types.push_back(42);
      face_offsets.push_back(static_cast<std::int64_t>(faces.size()));
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.n_points() << "\" NumberOfCells=\"" << nc
      << "\">\n      <Points>\n";
  array(out, "Float64", "Points", 3, points);
  out << "      </Points>\n      <Cells>\n";
  array(out, "Int64", "connectivity", 1, connectivity);
  array(out, "Int64", "offsets", 1, offsets);
  array(out, "UInt8", "types", 1, types);
  if (any_polyhedron) {
    array(out, "Int64", "faces", 1, faces);
    array(out, "Int64", "faceoffsets", 1, face_offsets);
  }
  out << "      </Cells>\n      <CellData>\n";
  for (const auto &field : fields) {
    const auto n = nc * static_cast<std::size_t>(field.n_components);
    if (field.values.size() < n) {
      throw RunError("field '" + field.name + "' has " + std::to_string(field.values.size()) +
                     " values for " + std::to_string(nc) + " cells");
    }
    array(out, "Float64", field.name, field.n_components,
          std::vector<double>(field.values.begin(), field.values.begin() + static_cast<long>(n)));
  }
  std::vector<std::int32_t> ranks(nc, rank);
  std::vector<std::int64_t> global(nc);
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    global[static_cast<std::size_t>(c)] = mesh.global_cell(c);
  }
  array(out, "Int32", "rank", 1, ranks);
  array(out, "Int64", "global_cell", 1, global);
  out << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(path, out.str());
}

std::string write_parallel_vtu(const mesh::PolyMesh &mesh, const par::Communicator &comm,
                               const std::string &base, const std::vector<CellField> &fields) {
  if (comm.is_serial()) {
    write_vtu(mesh, base + ".vtu", fields, 0);
    return base + ".vtu";
  }
  const std::string piece_base = std::filesystem::path(base).filename().string();
  write_vtu(mesh, base + "_" + std::to_string(comm.rank()) + ".vtu", fields, comm.rank());
  comm.barrier();
  if (comm.is_root()) {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" "
           "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PUnstructuredGrid "
           "GhostLevel=\"0\">\n    <PPoints>\n      <PDataArray type=\"Float64\" "
           "Name=\"Points\" NumberOfComponents=\"3\"/>\n    </PPoints>\n    <PCellData>\n";
    for (const auto &f : fields) {
      out << "      <PDataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
          << f.n_components << "\"/>\n";
    }
    out << "      <PDataArray type=\"Int32\" Name=\"rank\" NumberOfComponents=\"1\"/>\n"
        << "      <PDataArray type=\"Int64\" Name=\"global_cell\" NumberOfComponents=\"1\"/>\n"
        << "    </PCellData>\n";
    for (int r = 0; r < comm.size(); ++r) {
      out << "    <Piece Source=\"" << piece_base << "_" << r << ".vtu\"/>\n";
    }
    out << "  </PUnstructuredGrid>\n</VTKFile>\n";
    write_file_atomically(base + ".pvtu", out.str());
  }
  comm.barrier();
  return base + ".pvtu";
}

void write_patch_vtp(const mesh::PolyMesh &mesh, const std::string &path,
                     const std::vector<std::string> &patches,
                     const std::vector<FaceField> &fields) {
  std::vector<Index> chosen;
  if (patches.empty()) {
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
      if (mesh.patches()[p].type != "processor") {
        chosen.push_back(static_cast<Index>(p));
      }
    }
  }
  for (const auto &name : patches) {
    const Index p = mesh.find_patch(name);
    if (p < 0) {
      throw InputError("no patch '" + name + "' to write (" + path + ")");
    }
    chosen.push_back(p);
  }
  std::vector<Index> local(static_cast<std::size_t>(mesh.n_points()), -1);
  std::vector<double> points;
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  std::vector<std::int32_t> patch_id;
  for (Index p : chosen) {
    const auto &patch = mesh.patches()[static_cast<std::size_t>(p)];
    for (Index f = patch.start; f < patch.end(); ++f) {
      for (Index v : mesh.face_points(f)) {
        auto &l = local[static_cast<std::size_t>(v)];
        if (l < 0) {
          l = static_cast<Index>(points.size() / 3);
          const Vec3 &x = mesh.point(v);
          points.insert(points.end(), {x.x(), x.y(), x.z()});
        }
        connectivity.push_back(l);
      }
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
      patch_id.push_back(p);
    }
  }
  const std::size_t n_faces = offsets.size();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << points.size() / 3 << "\" NumberOfPolys=\"" << n_faces
      << "\">\n      <Points>\n";
  array(out, "Float64", "Points", 3, points);
  out << "      </Points>\n      <Polys>\n";
  array(out, "Int64", "connectivity", 1, connectivity);
  array(out, "Int64", "offsets", 1, offsets);
  out << "      </Polys>\n      <CellData>\n";
  for (const auto &field : fields) {
    const auto n = n_faces * static_cast<std::size_t>(field.n_components);
    if (field.values.size() != n) {
      throw RunError("face field '" + field.name + "' has " + std::to_string(field.values.size()) +
                     " values for " + std::to_string(n_faces) + " faces");
    }
    array(out, "Float64", field.name, field.n_components,
          std::vector<double>(field.values.begin(), field.values.end()));
  }
  array(out, "Int32", "patch", 1, patch_id);
  out << "      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_file_atomically(path, out.str());
}

void PvdSeries::add(double t, const std::string &dataset) {
  entries_.emplace_back(t, dataset);
  std::ostringstream out;
  out << std::setprecision(17)
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto &[time, file] : entries_) {
    out << "    <DataSet timestep=\"" << time << "\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, out.str());
}

} // namespace vtank::io
