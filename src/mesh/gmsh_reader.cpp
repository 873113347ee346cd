#include "vtank/core/error.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/mesh/gmsh_mesh.hpp"
#include "vtank/mesh/mesh_builder.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace vtank::mesh {
namespace {

// Tokens and raw binary reads over the whole file, with line tracking for messages.
class MshStream {
public:
  MshStream(const std::string &text, std::string name) : text_(text), name_(std::move(name)) {}
  bool binary = false;
  std::string section = "file";

  [[noreturn]] void fail(const std::string &m) const {
    throw InputError(SourceLocation{name_, binary ? 0 : line_, ""},
                     m + (section.empty() ? "" : " (in " + section + ")"));
  }
  bool at_end() {
    skip();
    return pos_ >= text_.size();
  }
  std::string word() {
    skip();
    if (pos_ >= text_.size()) {
      fail("unexpected end of file");
    }
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      ++pos_;
    }
    return text_.substr(b, pos_ - b);
  }
  template <class T> T number() {
    skip();
    T v{};
    const char *b = text_.data() + pos_;
    const auto [p, ec] = std::from_chars(b, text_.data() + text_.size(), v);
    if (ec != std::errc() || p == b) {
      if (pos_ >= text_.size()) {
        fail("unexpected end of file");
      }
      fail("expected a number, found '" + text_.substr(pos_, 12) + "'");
    }
    pos_ += static_cast<std::size_t>(p - b);
    return v;
  }
  template <class T> T raw() {
    T v{};
    if (sizeof(T) > text_.size() - pos_) {
      fail("unexpected end of file (binary data truncated)");
    }
    std::memcpy(&v, text_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // An integer count/tag: ASCII token or binary of type T.
  template <class T> long long value() {
    return binary ? static_cast<long long>(raw<T>()) : static_cast<long long>(number<long long>());
  }
  double real() { return binary ? raw<double>() : number<double>(); }
  void end_of_line() { // the newline after the ASCII header of a binary section
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      ++pos_;
    }
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
    }
  }
  void skip_to(const std::string &marker) {
    const auto p = text_.find(marker, pos_);
    if (p == std::string::npos) {
      fail("missing " + marker);
    }
    line_ += static_cast<int>(std::count(text_.begin() + static_cast<long>(pos_),
                                         text_.begin() + static_cast<long>(p), '\n'));
    pos_ = p + marker.size();
  }
  void expect(const std::string &w) {
    const std::string got = word();
    if (got != w) {
      fail("expected " + w + ", found '" + got.substr(0, 40) + "'");
    }
  }
  std::size_t remaining() const { return text_.size() - pos_; }
  void rest_of_line(std::string &out) {
    skip();
    const std::size_t b = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      ++pos_;
    }
    out = text_.substr(b, pos_ - b);
  }

private:
  void skip() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      line_ += text_[pos_] == '\n' ? 1 : 0;
      ++pos_;
    }
  }
  const std::string &text_;
  std::string name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

std::size_t nodes_of_type(int type) {
  switch (type) {
  case 15:
    return 1; // point
  case 1:
    return 2; // line
  case 2:
    return 3; // triangle
  case 3:
    return 4; // quadrangle
  case 4:
    return 4; // tetrahedron
  case 5:
    return 8; // hexahedron
  case 6:
    return 6; // prism
  case 7:
    return 5; // pyramid
  default:
    return 0;
  }
}

std::string patch_type_for(const std::string &name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("wall") != std::string::npos) {
    return "wall";
  }
  if (lower.find("symmetry") != std::string::npos) {
    return "symmetryPlane";
  }
  if (lower.find("empty") != std::string::npos || lower == "frontandback") {
    return "empty";
  }
  return "patch";
}

struct Element {
  int dim;
  int entity;
  int type;
  std::vector<long long> nodes;
};

// Signed volume of a standard-shape element from its outward faces (fan triangles about the
// element's node centroid); negative when the element is numbered inside out.
double element_volume(const std::vector<Vec3> &x, CellShape shape) {
  static const std::vector<std::vector<int>> tet = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  static const std::vector<std::vector<int>> pyr = {
      {0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  static const std::vector<std::vector<int>> prism = {
      {0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  static const std::vector<std::vector<int>> hex = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                    {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const auto &faces = shape == CellShape::tetrahedron ? tet
                      : shape == CellShape::pyramid   ? pyr
                      : shape == CellShape::prism     ? prism
                                                      : hex;
  Vec3 c = Vec3::Zero();
  for (const auto &p : x) {
    c += p / static_cast<double>(x.size());
  }
  double v = 0.0;
  for (const auto &f : faces) {
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
      const Vec3 &a = x[static_cast<std::size_t>(f[0])];
      const Vec3 &b = x[static_cast<std::size_t>(f[i])];
      const Vec3 &d = x[static_cast<std::size_t>(f[i + 1])];
      v += (a - c).dot((b - c).cross(d - c)) / 6.0;
    }
  }
  return v;
}

// Node permutation that mirrors a standard element (turns it the right way out).
std::vector<int> mirror(CellShape shape) {
  switch (shape) {
  case CellShape::tetrahedron:
    return {0, 2, 1, 3};
  case CellShape::pyramid:
    return {0, 3, 2, 1, 4};
  case CellShape::prism:
    return {3, 4, 5, 0, 1, 2};
  case CellShape::hexahedron:
    return {4, 5, 6, 7, 0, 1, 2, 3};
  }
  return {};
}

PolyMesh build_gmsh_mesh(const std::vector<Vec3> &nodes,
                         const std::unordered_map<long long, Index> &node_index,
                         const std::vector<Element> &elements,
                         const std::map<std::pair<int, int>, std::vector<int>> &physicals,
                         const std::map<int, std::string> &physical_names,
                         const std::string &file) {
  auto lookup = [&](long long tag) {
    const auto it = node_index.find(tag);
    if (it == node_index.end()) {
      throw InputError(SourceLocation{file, 0, ""},
                       "element refers to undefined node " + std::to_string(tag));
    }
    return it->second;
  };
  auto group_name = [&](int dim, int entity, const char *prefix) -> std::string {
    const auto it = physicals.find({dim, entity});
    if (it == physicals.end() || it->second.empty()) {
      return {};
    }
    const int tag = it->second.front();
    const auto n = physical_names.find(tag);
    return n != physical_names.end() ? n->second : prefix + std::to_string(tag);
  };
  std::vector<Index> compact(nodes.size(), -1);
  std::vector<Vec3> points;
  std::size_t n_cells = 0;
  for (const auto &e : elements) {
    if (e.dim != 3) {
      continue;
    }
    ++n_cells;
    for (long long t : e.nodes) {
      const Index i = lookup(t);
      if (compact[static_cast<std::size_t>(i)] < 0) {
        compact[static_cast<std::size_t>(i)] = 0;
      }
    }
  }
  if (n_cells == 0) {
    throw InputError(SourceLocation{file, 0, ""}, "no 3-D elements (a 2-D mesh must be extruded "
                                                  "to one cell thickness)");
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (compact[i] == 0) {
      compact[i] = static_cast<Index>(points.size());
      points.push_back(nodes[i]);
    }
  }
  MeshBuilder builder;
  builder.set_points(points);
  // Patches in order of their physical tags for reproducible numbering.
  std::map<std::string, Index> patch_of;
  for (const auto &e : elements) {
    if (e.dim == 2) {
      const std::string name = group_name(2, e.entity, "surface_");
      if (!name.empty() && !patch_of.contains(name)) {
        patch_of[name] = builder.add_patch(name, patch_type_for(name));
      }
    }
  }
  for (const auto &e : elements) {
    std::vector<Index> ids;
    for (long long t : e.nodes) {
      ids.push_back(compact[static_cast<std::size_t>(lookup(t))]);
    }
    if (e.dim == 2) {
      const std::string name = group_name(2, e.entity, "surface_");
      if (!name.empty() && std::all_of(ids.begin(), ids.end(), [](Index i) { return i >= 0; })) {
        builder.tag_boundary_face(ids, patch_of[name]);
      }
      continue;
    }
    const CellShape shape = shape_from_node_count(ids.size());
    std::vector<Vec3> x;
    for (Index i : ids) {
      x.push_back(points[static_cast<std::size_t>(i)]);
    }
    if (element_volume(x, shape) < 0) {
      const auto perm = mirror(shape);
      std::vector<Index> flipped(ids.size());
      for (std::size_t k = 0; k < ids.size(); ++k) {
        flipped[k] = ids[static_cast<std::size_t>(perm[k])];
      }
      ids = flipped;
    }
    const Index cell = builder.add_cell(shape, ids);
    const std::string zone = group_name(3, e.entity, "volume_");
    if (!zone.empty()) {
      builder.add_to_cell_zone(zone, cell);
    }
  }
  try {
    return builder.build();
  } catch (const InputError &err) {
    throw InputError(SourceLocation{file, 0, ""}, err.message());
  }
}

} // namespace

PolyMesh parse_gmsh(const std::string &content, const std::string &name) {
  MshStream s(content, name);
  std::map<int, std::string> physical_names;                 // (tag) → name, any dimension
  std::map<std::pair<int, int>, std::vector<int>> physicals; // (dim, entity) → physical tags
  std::unordered_map<long long, Index> node_index;
  std::vector<Vec3> nodes;
  std::vector<Element> elements;
  bool have_format = false;
  bool have_nodes = false;
  bool have_elements = false;
  while (!s.at_end()) {
    const std::string header = s.word();
    if (header.size() < 2 || header[0] != '$') {
      s.fail("expected a section such as $Nodes, found '" + header.substr(0, 40) + "'");
    }
    const std::string sec = header.substr(1);
    s.section = header;
    if (sec == "MeshFormat") {
      const std::string version = s.word();
      const int file_type = s.number<int>();
      const int data_size = s.number<int>();
      if (version != "4.1") {
        s.fail("MSH version " + version +
               " is not supported (need 4.1; in Gmsh: "
               "-format msh41 or Mesh.MshFileVersion = 4.1)");
      }
      if (data_size != 8) {
        s.fail("data size " + std::to_string(data_size) + " is not supported (need 8)");
      }
      s.binary = file_type == 1;
      if (s.binary) {
        s.end_of_line();
        if (s.raw<int>() != 1) {
          s.fail("binary file of the other endianness");
        }
      }
      have_format = true;
    } else if (sec == "PhysicalNames") {
      const int n = s.number<int>();
      for (int i = 0; i < n; ++i) {
        (void)s.number<int>();
        const int tag = s.number<int>();
        std::string rest;
        s.rest_of_line(rest);
        const auto a = rest.find('"');
        const auto b = rest.rfind('"');
        if (a == std::string::npos || b == a) {
          s.fail("physical name must be quoted");
        }
        physical_names[tag] = rest.substr(a + 1, b - a - 1);
      }
    } else if (sec == "Entities") {
      if (!have_format) {
        s.fail("$Entities before $MeshFormat");
      }
      if (s.binary) {
        s.end_of_line();
      }
      long long counts[4];
      for (auto &c : counts) {
        c = s.value<std::uint64_t>();
        if (c < 0 || static_cast<std::size_t>(c) > s.remaining()) {
          s.fail("bad entity count");
        }
      }
      for (int dim = 0; dim < 4; ++dim) {
        for (long long e = 0; e < counts[dim]; ++e) {
          const int tag = static_cast<int>(s.value<int>());
          for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) {
            (void)s.real();
          }
          const long long nphys = s.value<std::uint64_t>();
          if (nphys < 0 || static_cast<std::size_t>(nphys) > s.remaining()) {
            s.fail("bad physical tag count");
          }
          auto &list = physicals[{dim, tag}];
          for (long long k = 0; k < nphys; ++k) {
            list.push_back(static_cast<int>(s.value<int>()));
          }
          if (dim > 0) {
            const long long nb = s.value<std::uint64_t>();
            if (nb < 0 || static_cast<std::size_t>(nb) > s.remaining()) {
              s.fail("bad bounding entity count");
            }
            for (long long k = 0; k < nb; ++k) {
              (void)s.value<int>();
            }
          }
        }
      }
    } else if (sec == "Nodes") {
      if (!have_format) {
        s.fail("$Nodes before $MeshFormat");
      }
      if (s.binary) {
        s.end_of_line();
      }
      const long long blocks = s.value<std::uint64_t>();
      const long long total = s.value<std::uint64_t>();
      (void)s.value<std::uint64_t>();
      (void)s.value<std::uint64_t>();
      if (blocks < 0 || total < 0 || static_cast<std::size_t>(total) > s.remaining()) {
        s.fail("bad node count");
      }
      nodes.reserve(static_cast<std::size_t>(total));
      for (long long b = 0; b < blocks; ++b) {
        (void)s.value<int>();
        (void)s.value<int>();
        const long long parametric = s.value<int>();
        const long long n = s.value<std::uint64_t>();
        if (n < 0 || static_cast<std::size_t>(n) > s.remaining() || parametric != 0) {
          s.fail(parametric != 0 ? "parametric nodes are not supported" : "bad node block size");
        }
        std::vector<long long> tags(static_cast<std::size_t>(n));
        for (auto &t : tags) {
          t = s.value<std::uint64_t>();
        }
        for (long long t : tags) {
          Vec3 x;
          x.x() = s.real();
          x.y() = s.real();
          x.z() = s.real();
          if (!node_index.emplace(t, static_cast<Index>(nodes.size())).second) {
            s.fail("node " + std::to_string(t) + " defined twice");
          }
          nodes.push_back(x);
        }
      }
      have_nodes = true;
    } else if (sec == "Elements") {
      if (!have_format) {
        s.fail("$Elements before $MeshFormat");
      }
      if (s.binary) {
        s.end_of_line();
      }
      const long long blocks = s.value<std::uint64_t>();
      const long long total = s.value<std::uint64_t>();
      (void)s.value<std::uint64_t>();
      (void)s.value<std::uint64_t>();
      if (blocks < 0 || total < 0 || static_cast<std::size_t>(total) > s.remaining()) {
        s.fail("bad element count");
      }
      for (long long b = 0; b < blocks; ++b) {
        const int dim = static_cast<int>(s.value<int>());
        const int entity = static_cast<int>(s.value<int>());
        const int type = static_cast<int>(s.value<int>());
        const long long n = s.value<std::uint64_t>();
        const std::size_t nn = nodes_of_type(type);
        if (nn == 0) {
          s.fail("element type " + std::to_string(type) +
                 " is not supported (first-order elements only)");
        }
        if (n < 0 || static_cast<std::size_t>(n) > s.remaining()) {
          s.fail("bad element block size");
        }
        for (long long e = 0; e < n; ++e) {
          (void)s.value<std::uint64_t>();
          Element el{dim, entity, type, std::vector<long long>(nn)};
          for (auto &v : el.nodes) {
            v = s.value<std::uint64_t>();
          }
          if (dim >= 2) {
            elements.push_back(std::move(el));
          }
        }
      }
      have_elements = true;
    } else {
      s.skip_to("$End" + sec);
      continue;
    }
    s.section = header;
    s.expect("$End" + sec);
  }
  s.section.clear();
  if (!have_format || !have_nodes || !have_elements) {
    s.fail(std::string("incomplete mesh file: missing ") + (!have_format  ? "$MeshFormat"
                                                            : !have_nodes ? "$Nodes"
                                                                          : "$Elements"));
  }
  return build_gmsh_mesh(nodes, node_index, elements, physicals, physical_names, name);
}

} // namespace vtank::mesh

namespace vtank::mesh {

PolyMesh read_gmsh(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{path, 0, ""}, "cannot open mesh file");
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_gmsh(ss.str(), path);
}

PolyMesh read_mesh(const std::string &path) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) {
    return read_foam_mesh(path);
  }
  if (fs::path(path).extension() == ".msh") {
    return read_gmsh(path);
  }
  if (!fs::exists(path)) {
    throw InputError(SourceLocation{path, 0, ""}, "no such file or directory");
  }
  throw InputError(SourceLocation{path, 0, ""},
                   "unknown mesh format (expected an OpenFOAM case directory or a .msh file)");
}

} // namespace vtank::mesh
