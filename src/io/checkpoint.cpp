#include "vtank/io/checkpoint.hpp"

#include "vtank/core/error.hpp"
#include "vtank/io/vtk_writer.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vtank::io {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'V', 'T', 'K', 'C', 'P', 'T', '0', '1'};

std::uint64_t fnv1a(const void *data, std::size_t n, std::uint64_t h = 1469598103934665603ULL) {
  const auto *p = static_cast<const unsigned char *>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h = (h ^ p[i]) * 1099511628211ULL;
  }
  return h;
}

std::uint64_t decomposition_hash(const mesh::PolyMesh &mesh) {
  std::uint64_t h = fnv1a(nullptr, 0);
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const std::int64_t g = mesh.global_cell(c);
    h = fnv1a(&g, sizeof g, h);
  }
  return h;
}

template <class T> void put(std::string &out, const T &v) {
  out.append(reinterpret_cast<const char *>(&v), sizeof(T));
}

class Reader {
public:
  Reader(std::string bytes, std::string file) : bytes_(std::move(bytes)), file_(std::move(file)) {}
  template <class T> T get() {
    T v{};
    take(&v, sizeof(T));
    return v;
  }
  void take(void *out, std::size_t n) {
    if (n > bytes_.size() - pos_) {
      fail("truncated checkpoint file");
    }
    std::memcpy(out, bytes_.data() + pos_, n);
    pos_ += n;
  }
  [[noreturn]] void fail(const std::string &m) const {
    throw InputError(SourceLocation{file_, 0, ""}, m);
  }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] const std::string &bytes() const { return bytes_; }

private:
  std::string bytes_;
  std::string file_;
  std::size_t pos_ = 0;
};

std::string rank_file(const fs::path &dir, int rank) {
  return (dir / ("rank_" + std::to_string(rank) + ".bin")).string();
}

} // namespace

const std::vector<double> &Checkpoint::array(const std::string &name) const {
  for (const auto &[n, v] : arrays) {
    if (n == name) {
      return v;
    }
  }
  throw InputError("checkpoint has no array '" + name + "'");
}

void write_checkpoint(const std::string &dir, const par::Communicator &comm,
                      const mesh::PolyMesh &mesh, const Checkpoint &data) {
  const fs::path final_dir(dir);
  const fs::path partial(dir + ".partial");
  if (comm.is_root()) {
    fs::remove_all(partial);
    fs::create_directories(partial);
  }
  comm.barrier();
  std::string out(kMagic, sizeof kMagic);
  put(out, static_cast<std::int32_t>(comm.size()));
  put(out, static_cast<std::int32_t>(comm.rank()));
  put(out, static_cast<std::int64_t>(mesh.n_cells()));
  put(out, decomposition_hash(mesh));
  put(out, data.time);
  put(out, data.step);
  put(out, static_cast<std::uint64_t>(data.arrays.size()));
  for (const auto &[name, values] : data.arrays) {
    put(out, static_cast<std::uint64_t>(name.size()));
    out += name;
    put(out, static_cast<std::uint64_t>(values.size()));
    out.append(reinterpret_cast<const char *>(values.data()), values.size() * sizeof(double));
  }
  put(out, fnv1a(out.data(), out.size()));
  write_file_atomically(rank_file(partial, comm.rank()), out);
  comm.barrier();
  if (comm.is_root()) {
    std::ostringstream manifest;
    manifest << "{\"format\": \"vtank checkpoint 1\", \"ranks\": " << comm.size()
             << ", \"step\": " << data.step << "}\n";
    write_file_atomically((partial / "checkpoint.json").string(), manifest.str());
    const fs::path old(dir + ".old");
    fs::remove_all(old);
    if (fs::exists(final_dir)) {
      fs::rename(final_dir, old);
    }
    fs::rename(partial, final_dir);
    fs::remove_all(old);
  }
  comm.barrier();
}

Checkpoint read_checkpoint(const std::string &dir, const par::Communicator &comm,
                           const mesh::PolyMesh &mesh) {
  const std::string file = rank_file(dir, comm.rank());
  if (!fs::is_regular_file(fs::path(dir) / "checkpoint.json")) {
    throw InputError(SourceLocation{dir, 0, ""}, "not a complete checkpoint (no checkpoint.json)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{file, 0, ""},
                     "missing checkpoint file for rank " + std::to_string(comm.rank()));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  Reader r(ss.str(), file);
  if (r.bytes().size() < sizeof kMagic + 8 ||
      std::memcmp(r.bytes().data(), kMagic, sizeof kMagic) != 0) {
    r.fail("not a vtank checkpoint file");
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, r.bytes().data() + r.bytes().size() - 8, 8);
  if (stored != fnv1a(r.bytes().data(), r.bytes().size() - 8)) {
    r.fail("checksum mismatch (corrupt checkpoint)");
  }
  char magic[8];
  r.take(magic, 8);
  const auto ranks = r.get<std::int32_t>();
  const auto rank = r.get<std::int32_t>();
  const auto cells = r.get<std::int64_t>();
  const auto hash = r.get<std::uint64_t>();
  if (ranks != comm.size() || rank != comm.rank()) {
    r.fail("written by " + std::to_string(ranks) + " ranks; this run has " +
           std::to_string(comm.size()) + " (restart needs the same rank count)");
  }
  if (cells != mesh.n_cells() || hash != decomposition_hash(mesh)) {
    r.fail("written for another mesh or decomposition (" + std::to_string(cells) +
           " cells on this rank, now " + std::to_string(mesh.n_cells()) + ")");
  }
  Checkpoint data;
  data.time = r.get<double>();
  data.step = r.get<std::int64_t>();
  const auto n = r.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto len = r.get<std::uint64_t>();
    if (len > r.bytes().size()) {
      r.fail("corrupt array name");
    }
    std::string name(static_cast<std::size_t>(len), '\0');
    r.take(name.data(), name.size());
    const auto count = r.get<std::uint64_t>();
    if (count > r.bytes().size() / sizeof(double)) {
      r.fail("corrupt array size");
    }
    std::vector<double> values(static_cast<std::size_t>(count));
    r.take(values.data(), values.size() * sizeof(double));
    data.arrays.emplace_back(std::move(name), std::move(values));
  }
  return data;
}

} // namespace vtank::io
