// VTK XML output, CSV monitors and checkpoint/restart.
#include "vtank/core/error.hpp"
#include "vtank/io/checkpoint.hpp"
#include "vtank/io/csv_monitor.hpp"
#include "vtank/io/vtk_writer.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/polyhedral_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace vtank::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path &p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<unsigned char> unbase64(const std::string &s) {
  std::vector<unsigned char> out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    int d = -1;
    if (c >= 'A' && c <= 'Z')
      d = c - 'A';
    else if (c >= 'a' && c <= 'z')
      d = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      d = c - '0' + 52;
    else if (c == '+')
      d = 62;
    else if (c == '/')
      d = 63;
    if (d < 0)
      continue;
    v = (v << 6U) | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((v >> static_cast<unsigned>(bits)) & 0xFFU));
    }
  }
  return out;
}

// Decoded payload of the DataArray called `name` (after its UInt64 byte count, checked).
template <class T> std::vector<T> data_array(const std::string &xml, const std::string &name) {
  const std::regex re("Name=\"" + name + "\"[^>]*format=\"binary\">\\s*([A-Za-z0-9+/=]+)");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(xml, m, re)) << name;
  const auto bytes = unbase64(m[1].str());
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  EXPECT_EQ(n, bytes.size() - 8) << name;
  std::vector<T> v(n / sizeof(T));
  std::memcpy(v.data(), bytes.data() + 8, n);
  return v;
}

TEST(Vtk, Base64MatchesRfc4648Vectors) {
  auto enc = [](const std::string &s) {
    return base64({reinterpret_cast<const unsigned char *>(s.data()), s.size()});
  };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
}

TEST(Vtk, HexAndPolyhedralPiecesCarryGeometryAndFields) {
  const auto dir = fs::temp_directory_path() / "vtank_vtk_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto hex = mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {2, 3, 4});
  std::vector<double> p(static_cast<std::size_t>(hex.n_cells()));
  std::vector<double> u(3 * p.size());
  for (Index c = 0; c < hex.n_cells(); ++c) {
    p[static_cast<std::size_t>(c)] = hex.cell_centre(c).x();
    for (int k = 0; k < 3; ++k) {
      u[3 * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)] = hex.cell_centre(c)[k];
    }
  }
  write_vtu(hex, (dir / "hex.vtu").string(), {{"p", 1, p}, {"U", 3, u}});
  const std::string xml = slurp(dir / "hex.vtu");
  EXPECT_NE(xml.find("NumberOfPoints=\"60\" NumberOfCells=\"24\""), std::string::npos);
  const auto types = data_array<unsigned char>(xml, "types");
  ASSERT_EQ(types.size(), 24U);
  EXPECT_EQ(types[0], 12); // VTK_HEXAHEDRON
  EXPECT_EQ(data_array<double>(xml, "p"), p);
  EXPECT_EQ(data_array<double>(xml, "U"), u);
  EXPECT_EQ(data_array<double>(xml, "Points").size(), 3U * 60U);
  // The first hexahedron's node order reproduces its volume as a VTK hexahedron.
  const auto conn = data_array<std::int64_t>(xml, "connectivity");
  const auto pts = data_array<double>(xml, "Points");
  auto x = [&](int i) {
    const auto k = static_cast<std::size_t>(conn[static_cast<std::size_t>(i)]);
    return Vec3(pts[3 * k], pts[3 * k + 1], pts[3 * k + 2]);
  };
  // VTK hex: 0-3 bottom counter-clockwise, 4-7 above; edge vectors form a right-handed frame.
  EXPECT_GT((x(1) - x(0)).cross(x(3) - x(0)).dot(x(4) - x(0)), 0.0);

  const auto poly = mesh::checkerboard_polyhedral_box(Vec3(0, 0, 0), Vec3(1, 1, 1), {2, 2, 2});
  write_vtu(poly, (dir / "poly.vtu").string(), {});
  const std::string pxml = slurp(dir / "poly.vtu");
  const auto ptypes = data_array<unsigned char>(pxml, "types");
  EXPECT_EQ(std::count(ptypes.begin(), ptypes.end(), 42), 4); // the 4 unsplit cells
  const auto faces = data_array<std::int64_t>(pxml, "faces");
  EXPECT_EQ(faces.size(), 4U * (1 + 24 * 5));
  EXPECT_EQ(faces[0], 24);

  PvdSeries series((dir / "run.pvd").string());
  series.add(0.0, "hex.vtu");
  series.add(0.5, "poly.vtu");
  const std::string pvd = slurp(dir / "run.pvd");
  EXPECT_NE(pvd.find("<DataSet timestep=\"0.5\" part=\"0\" file=\"poly.vtu\"/>"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Vtk, PatchSurfaceHasTheFacesAndAreaOfThePatch) {
  const auto m = mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 2, 3), {2, 3, 4});
  const auto file = fs::temp_directory_path() / "vtank_patch.vtp";
  const std::vector<double> fx(12, 0.5); // xmin has 3 × 4 faces
  write_patch_vtp(m, file.string(), {"xmin"}, {{"p", 1, fx}});
  const std::string xml = slurp(file);
  EXPECT_NE(xml.find("NumberOfPolys=\"12\""), std::string::npos);
  const auto pts = data_array<double>(xml, "Points");
  EXPECT_EQ(pts.size(), 3U * 20U); // 4 × 5 points on x = 0
  for (std::size_t i = 0; i < pts.size(); i += 3) {
    EXPECT_EQ(pts[i], 0.0);
  }
  EXPECT_EQ(data_array<double>(xml, "p"), fx);
  EXPECT_THROW(write_patch_vtp(m, file.string(), {"nozzle"}, {}), InputError);
  fs::remove(file);
}

TEST(CsvMonitor, RowsRoundTripExactly) {
  const auto file = fs::temp_directory_path() / "vtank_monitor.csv";
  {
    CsvMonitor mon(file.string(), {"time", "Fx"});
    const double a[2] = {0.1, 1.0 / 3.0};
    mon.row(a);
    const double b[1] = {1.0};
    EXPECT_THROW(mon.row(b), RunError);
  }
  std::ifstream in(file);
  std::string header;
  std::string row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "time,Fx");
  EXPECT_EQ(std::stod(row.substr(row.find(',') + 1)), 1.0 / 3.0);
  fs::remove(file);
}

TEST(Checkpoint, RestartIsBitIdenticalAndCorruptionIsDetected) {
  const auto m =
      mesh::distort_mesh(mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {4, 4, 4}), 0.2, 2);
  const auto comm = par::Communicator::serial();
  Checkpoint cp;
  cp.time = 0.125;
  cp.step = 42;
  std::vector<double> field(static_cast<std::size_t>(m.n_cells()));
  for (std::size_t i = 0; i < field.size(); ++i) {
    field[i] = std::sin(static_cast<double>(i)) / 3.0;
  }
  cp.arrays = {{"p", field}, {"U", std::vector<double>(3 * field.size(), -0.7)}};
  const auto dir = (fs::temp_directory_path() / "vtank_checkpoint").string();
  fs::remove_all(dir);
  write_checkpoint(dir, comm, m, cp);
  cp.arrays[0].second[0] = 99.0; // an older checkpoint is replaced atomically
  write_checkpoint(dir, comm, m, cp);
  EXPECT_FALSE(fs::exists(dir + ".partial"));
  const Checkpoint back = read_checkpoint(dir, comm, m);
  EXPECT_EQ(back.time, 0.125);
  EXPECT_EQ(back.step, 42);
  EXPECT_EQ(std::memcmp(back.array("p").data(), cp.arrays[0].second.data(),
                        field.size() * sizeof(double)),
            0);
  EXPECT_EQ(back.array("U"), cp.arrays[1].second);
  // Another mesh is refused.
  const auto other = mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {3, 3, 3});
  try {
    (void)read_checkpoint(dir, comm, other);
    ADD_FAILURE() << "no error";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("written for another mesh or decomposition"),
              std::string::npos);
  }
  // One flipped byte is caught by the checksum.
  const auto file = fs::path(dir) / "rank_0.bin";
  std::string bytes = slurp(file);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 1);
  std::ofstream(file, std::ios::binary) << bytes;
  try {
    (void)read_checkpoint(dir, comm, m);
    ADD_FAILURE() << "no error";
  } catch (const InputError &e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": checksum mismatch (corrupt checkpoint)");
  }
  fs::remove_all(dir);
}

} // namespace
} // namespace vtank::io
