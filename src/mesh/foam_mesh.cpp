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
    for (const auto &z : zones) {
      for (Index f : z.items) {
        if (f < 0 || f >= mesh.n_faces()) {
          throw InputError(SourceLocation{(dir / "faceZones").string(), 0, z.name},
                           "face " + std::to_string(f) + " out of range");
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
