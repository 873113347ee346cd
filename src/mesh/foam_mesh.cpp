#include "vtank/mesh/foam_mesh.hpp"

#include "vtank/core/error.hpp"
#include "vtank/mesh/foam_stream.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>

namespace vtank::mesh {
namespace fs = std::filesystem;
namespace {

bool has_file(const fs::path &dir, const char *name) {
  return fs::is_regular_file(dir / name) || fs::is_regular_file(dir / (std::string(name) + ".gz"));
}

std::vector<Patch> read_boundary(const std::string &file) {
  FoamStream s(file, "boundary");
  if (s.peek() != '(') {
    (void)s.read_integer();
  }
  s.expect('(');
  std::vector<Patch> patches;
  while (!s.accept(')')) {
    Patch p;
    p.name = s.read_word();
    s.expect('{');
    bool has_start = false;
    bool has_size = false;
    while (!s.accept('}')) {
      const std::string key = s.read_word();
      if (key == "type") {
        p.type = s.read_word();
        s.expect(';');
      } else if (key == "nFaces" || key == "startFace" || key == "neighbProcNo") {
        const auto v = s.read_integer();
        if (v < 0 || v > std::numeric_limits<Index>::max()) {
          s.fail("patch '" + p.name + "': bad " + key + " " + std::to_string(v));
        }
        s.expect(';');
        if (key == "nFaces") {
          p.size = static_cast<Index>(v);
          has_size = true;
        } else if (key == "startFace") {
          p.start = static_cast<Index>(v);
          has_start = true;
        } else {
          p.neighbour_rank = static_cast<int>(v);
        }
      } else {
        s.skip_value();
      }
    }
    if (!has_start || !has_size) {
      s.fail("patch '" + p.name + "' lacks " + std::string(has_start ? "nFaces" : "startFace"));
    }
    patches.push_back(std::move(p));
  }
  return patches;
}

std::vector<Zone> read_zones(const std::string &file, const char *labels_key) {
  FoamStream s(file, "zones");
  if (s.peek() != '(') {
    (void)s.read_integer();
  }
  s.expect('(');
  std::vector<Zone> zones;
  while (!s.accept(')')) {
    Zone z;
    z.name = s.read_word();
    s.expect('{');
    while (!s.accept('}')) {
      const std::string key = s.read_word();
      if (key == labels_key || key == "flipMap") {
        const char c = s.peek();
        if (c != '(' && (c < '0' || c > '9')) {
          (void)s.read_word(); // List<label>, List<bool>
        }
        if (key == labels_key) {
          z.items = s.read_label_list();
        } else {
          z.flip = s.read_bool_list();
        }
        s.expect(';');
      } else {
        s.skip_value();
      }
    }
    zones.push_back(std::move(z));
  }
  return zones;
}

} // namespace

std::vector<Index> upper_triangular_order(std::vector<Index> &offsets, std::vector<Index> &points,
                                          std::vector<Index> &owner,
                                          std::vector<Index> &neighbour) {
  const std::size_t ni = neighbour.size();
  if (ni > owner.size() || offsets.size() != owner.size() + 1) {
    return {}; // inconsistent sizes: PolyMesh reports them
  }
  bool ordered = true;
  for (std::size_t f = 0; f < ni && ordered; ++f) {
    ordered =
        owner[f] < neighbour[f] && (f == 0 || owner[f] > owner[f - 1] ||
                                    (owner[f] == owner[f - 1] && neighbour[f] >= neighbour[f - 1]));
  }
  if (ordered) {
    return {};
  }
  std::vector<bool> flip(ni, false);
  for (std::size_t f = 0; f < ni; ++f) {
    if (owner[f] > neighbour[f]) {
      std::swap(owner[f], neighbour[f]);
      flip[f] = true;
    }
  }
  std::vector<std::size_t> order(ni);
  for (std::size_t f = 0; f < ni; ++f) {
    order[f] = f;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return owner[a] != owner[b] ? owner[a] < owner[b] : neighbour[a] < neighbour[b];
  });
  // map[old] = new face index, encoded as -(new + 1) when the face was reversed.
  std::vector<Index> map(owner.size());
  std::vector<Index> new_offsets{0};
  std::vector<Index> new_points;
  std::vector<Index> new_owner;
  std::vector<Index> new_neighbour;
  auto copy_face = [&](std::size_t f, bool reverse) {
    const auto b = static_cast<std::size_t>(offsets[f]);
    const auto e = static_cast<std::size_t>(offsets[f + 1]);
    if (b > e || e > points.size()) {
      return false;
    }
    if (reverse) {
      new_points.insert(new_points.end(), points.rbegin() + static_cast<long>(points.size() - e),
                        points.rbegin() + static_cast<long>(points.size() - b));
    } else {
      new_points.insert(new_points.end(), points.begin() + static_cast<long>(b),
                        points.begin() + static_cast<long>(e));
    }
    new_offsets.push_back(static_cast<Index>(new_points.size()));
    return true;
  };
  for (std::size_t k = 0; k < ni; ++k) {
    const std::size_t f = order[k];
    if (!copy_face(f, flip[f])) {
      return {};
    }
    map[f] = flip[f] ? -static_cast<Index>(k) - 1 : static_cast<Index>(k);
    new_owner.push_back(owner[f]);
    new_neighbour.push_back(neighbour[f]);
  }
  for (std::size_t f = ni; f < owner.size(); ++f) {
    if (!copy_face(f, false)) {
      return {};
    }
    map[f] = static_cast<Index>(f);
    new_owner.push_back(owner[f]);
  }
  offsets = std::move(new_offsets);
  points = std::move(new_points);
  owner = std::move(new_owner);
  neighbour = std::move(new_neighbour);
  return map;
}

std::string find_foam_mesh_dir(const std::string &path) {
  const fs::path p(path);
  for (const fs::path &dir : {p / "constant" / "polyMesh", p / "polyMesh", p}) {
    if (fs::is_directory(dir) && (has_file(dir, "faces") || has_file(dir, "owner"))) {
      return dir.string();
    }
  }
  if (!fs::exists(p)) {
    throw InputError(SourceLocation{path, 0, ""}, "no such file or directory");
  }
  throw InputError(SourceLocation{path, 0, ""},
                   "not an OpenFOAM case: no constant/polyMesh/faces file");
}

PolyMesh read_foam_mesh(const std::string &path) {
  const fs::path dir(find_foam_mesh_dir(path));
  // Check the boundary first: a mesh without it cannot be used at all.
  const auto patches = read_boundary((dir / "boundary").string());
  FoamStream points_file((dir / "points").string(), "points");
  auto points = points_file.read_vector_list();
  std::vector<Index> offsets;
  std::vector<Index> face_points;
  FoamStream faces_file((dir / "faces").string(), "faces");
  faces_file.read_faces(offsets, face_points);
  FoamStream owner_file((dir / "owner").string(), "owner");
  auto owner = owner_file.read_label_list();
  FoamStream neighbour_file((dir / "neighbour").string(), "neighbour");
  auto neighbour = neighbour_file.read_label_list();
  if (owner.size() + 1 != offsets.size()) {
    throw InputError(SourceLocation{owner_file.file(), 0, ""},
                     std::to_string(owner.size()) + " owners for " +
                         std::to_string(offsets.size() - 1) + " faces");
  }
  // Meshes from other tools may list internal faces in any order (or owner > neighbour):
  // renumber them into OpenFOAM's upper-triangular order, as renumberMesh would.
  const std::vector<Index> face_map =
      upper_triangular_order(offsets, face_points, owner, neighbour);
  PolyMesh mesh = [&] {
    try {
      return PolyMesh(std::move(points), std::move(offsets), std::move(face_points),
                      std::move(owner), std::move(neighbour), patches);
    } catch (const InputError &e) {
      throw InputError(SourceLocation{dir.string(), 0, ""}, e.message());
    }
  }();
  if (has_file(dir, "cellZones")) {
    auto zones = read_zones((dir / "cellZones").string(), "cellLabels");
    for (const auto &z : zones) {
      for (Index c : z.items) {
        if (c < 0 || c >= mesh.n_cells()) {
          throw InputError(SourceLocation{(dir / "cellZones").string(), 0, z.name},
                           "cell " + std::to_string(c) + " out of range");
        }
      }
    }
    mesh.set_cell_zones(std::move(zones));
  }
  if (has_file(dir, "faceZones")) {
    auto zones = read_zones((dir / "faceZones").string(), "faceLabels");
    for (auto &z : zones) {
      for (std::size_t i = 0; i < z.items.size(); ++i) {
        Index &f = z.items[i];
        if (f < 0 || f >= mesh.n_faces()) {
          throw InputError(SourceLocation{(dir / "faceZones").string(), 0, z.name},
                           "face " + std::to_string(f) + " out of range");
        }
        if (!face_map.empty()) {
          const Index mapped = face_map[static_cast<std::size_t>(f)];
          if (mapped < 0 && i < z.flip.size()) {
            z.flip[i] ^= 1U; // the face was turned round
          }
          f = mapped < 0 ? -mapped - 1 : mapped;
        }
      }
    }
    mesh.set_face_zones(std::move(zones));
  }
  return mesh;
}

namespace {

void header(std::ostream &out, const char *cls, const char *object) {
  out << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " << cls
      << ";\n    location    \"constant/polyMesh\";\n    object      " << object
      << ";\n}\n// written by vtank\n\n";
}

void write_labels(const fs::path &file, const char *object, const std::vector<Index> &v) {
  std::ofstream out(file);
  header(out, "labelList", object);
  out << v.size() << "\n(\n";
  for (Index i : v) {
    out << i << '\n';
  }
  out << ")\n";
}

} // namespace

void write_foam_mesh(const PolyMesh &mesh, const std::string &poly_mesh_dir) {
  const fs::path dir(poly_mesh_dir);
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "points");
    header(out, "vectorField", "points");
    out << std::setprecision(17) << mesh.n_points() << "\n(\n";
    for (const auto &x : mesh.points()) {
      out << '(' << x.x() << ' ' << x.y() << ' ' << x.z() << ")\n";
    }
    out << ")\n";
  }
  {
    std::ofstream out(dir / "faces");
    header(out, "faceList", "faces");
    out << mesh.n_faces() << "\n(\n";
    for (Index f = 0; f < mesh.n_faces(); ++f) {
      const auto pts = mesh.face_points(f);
      out << pts.size() << '(';
      for (std::size_t i = 0; i < pts.size(); ++i) {
        out << (i > 0 ? " " : "") << pts[i];
      }
      out << ")\n";
    }
    out << ")\n";
  }
  write_labels(dir / "owner", "owner", mesh.owners());
  write_labels(dir / "neighbour", "neighbour", mesh.neighbours());
  std::ofstream out(dir / "boundary");
  header(out, "polyBoundaryMesh", "boundary");
  out << mesh.patches().size() << "\n(\n";
  for (const auto &p : mesh.patches()) {
    out << "    " << p.name << "\n    {\n        type            " << p.type
        << ";\n        nFaces          " << p.size << ";\n        startFace       " << p.start
        << ";\n    }\n";
  }
  out << ")\n";
  for (const auto &[zones, file, key] :
       {std::tuple{&mesh.cell_zones(), "cellZones", "cellLabels"},
        std::tuple{&mesh.face_zones(), "faceZones", "faceLabels"}}) {
    if (zones->empty()) {
      continue;
    }
    std::ofstream zout(dir / file);
    header(zout, "regIOobject", file);
    zout << zones->size() << "\n(\n";
    for (const auto &z : *zones) {
      zout << z.name << "\n{\n    type " << (key[0] == 'c' ? "cellZone" : "faceZone") << ";\n    "
           << key << " List<label> " << z.items.size() << "(";
      for (std::size_t i = 0; i < z.items.size(); ++i) {
        zout << (i > 0 ? " " : "") << z.items[i];
      }
      zout << ");\n";
      if (key[0] == 'f') {
        zout << "    flipMap List<bool> " << z.items.size() << "(";
        for (std::size_t i = 0; i < z.items.size(); ++i) {
          zout << (i > 0 ? " " : "") << (i < z.flip.size() ? int(z.flip[i]) : 0);
        }
        zout << ");\n";
      }
      zout << "}\n";
    }
    zout << ")\n";
  }
}

} // namespace vtank::mesh
