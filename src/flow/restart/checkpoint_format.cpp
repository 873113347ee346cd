// Binary rank files of solver checkpoints (checkpoint_format.hpp).
#include "vtank/flow/restart/checkpoint_format.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>

namespace vtank::flow::detail {
namespace {

constexpr std::array<char, 8> kMagic{'V', 'T', 'N', 'K', 'S', 'O', 'L', 'V'};
constexpr std::uint64_t kFnvBasis = 1469598103934665603ULL;
/// Bytes before the header fields: magic, format version, total file size.
constexpr std::uint64_t kPreamble = 8 + 4 + 8;

std::uint64_t fnv1a(const void *data, std::size_t n, std::uint64_t h) {
  const auto *p = static_cast<const unsigned char *>(data);
  for (std::size_t i = 0; i < n; ++i)
    h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

template <class T> std::uint64_t hash_value(const T &v, std::uint64_t h) {
  return fnv1a(&v, sizeof v, h);
}

/// Streams bytes into an ostream and hashes them.
class HashingWriter {
public:
  explicit HashingWriter(std::ostream &out) : out_(out) {}
  void bytes(const void *data, std::size_t n) {
    out_.write(static_cast<const char *>(data), static_cast<std::streamsize>(n));
    hash_ = fnv1a(data, n, hash_);
  }
  template <class T> void put(const T &v) { bytes(&v, sizeof v); }
  [[nodiscard]] std::uint64_t hash() const { return hash_; }

private:
  std::ostream &out_;
  std::uint64_t hash_ = kFnvBasis;
};

template <class W> void put_header(W &w, const CheckpointHeader &h) {
  w.put(h.rank);
  w.put(h.global_cells);
  w.put(h.n_cells);
  w.put(h.n_total_cells);
  w.put(h.n_faces);
  w.put(h.n_internal_faces);
  w.put(h.ids_hash);
  w.put(h.geometry_hash);
  w.put(h.steady);
  w.put(h.time);
  w.put(h.step);
  w.put(h.dt);
  w.put(h.last_dt);
  w.put(h.dt_old);
  w.put(h.n_old);
}

/// Counts the bytes of the header.
struct SizeCounter {
  std::uint64_t n = 0;
  template <class T> void put(const T &) { n += sizeof(T); }
};

} // namespace

CheckpointHeader fingerprint(const mesh::PolyMesh &m) {
  CheckpointHeader h;
  h.rank = m.halo().comm().rank();
  h.global_cells = m.halo().comm().sum(static_cast<std::int64_t>(m.n_cells()));
  h.n_cells = m.n_cells();
  h.n_total_cells = m.n_total_cells();
  h.n_faces = m.n_faces();
  h.n_internal_faces = m.n_internal_faces();
  std::uint64_t ids = kFnvBasis, geometry = kFnvBasis;
  for (Index c = 0; c < m.n_cells(); ++c) {
    ids = hash_value(m.global_cell(c), ids);
    geometry = fnv1a(m.cell_centre(c).data(), 3 * sizeof(double), geometry);
    geometry = hash_value(m.cell_volume(c), geometry);
  }
  for (Index f = 0; f < m.n_faces(); ++f)
    geometry = fnv1a(m.face_area(f).data(), 3 * sizeof(double), geometry);
  h.ids_hash = ids;
  h.geometry_hash = geometry;
  return h;
}

void check_same_mesh(const CheckpointHeader &saved, const CheckpointHeader &now, int rank,
                     const std::string &file) {
  const auto fail = [&](const std::string &m) { throw InputError(SourceLocation{file, 0, ""}, m); };
  if (saved.rank != rank)
    fail(fmt::format("holds rank {}'s part, expected rank {}", saved.rank, rank));
  if (saved.global_cells != now.global_cells || saved.n_cells != now.n_cells ||
      saved.n_faces != now.n_faces || saved.n_internal_faces != now.n_internal_faces ||
      saved.n_total_cells != now.n_total_cells)
    fail(fmt::format("written for another mesh: {} cells in all, {} cells and {} faces on rank {}; "
                     "this mesh has {} cells in all, {} cells and {} faces there (to start from "
                     "another mesh's solution use [initial] map_from)",
                     saved.global_cells, saved.n_cells, saved.n_faces, rank, now.global_cells,
                     now.n_cells, now.n_faces));
  if (saved.ids_hash != now.ids_hash)
    fail(fmt::format("written for another decomposition of this mesh (rank {} holds other cells)",
                     rank));
  if (saved.geometry_hash != now.geometry_hash)
    fail("written for another mesh with the same cell and face counts (the geometry differs; "
         "to start from another mesh's solution use [initial] map_from)");
}

void write_rank_file(const std::string &file, const CheckpointHeader &header,
                     const std::vector<ArrayOut> &arrays) {
  SizeCounter counter;
  put_header(counter, header);
  std::uint64_t size = kPreamble + counter.n + 8;
  for (const auto &a : arrays)
    size += 8 + a.name.size() + 8 + a.count * sizeof(double);
  size += 8;
  write_file_atomically(file, [&](std::ostream &out) {
    HashingWriter w(out);
    w.bytes(kMagic.data(), kMagic.size());
    w.put(static_cast<std::int32_t>(kFormatVersion));
    w.put(size);
    put_header(w, header);
    w.put(static_cast<std::uint64_t>(arrays.size()));
    std::vector<double> buffer;
    for (const auto &a : arrays) {
      w.put(static_cast<std::uint64_t>(a.name.size()));
      w.bytes(a.name.data(), a.name.size());
      w.put(static_cast<std::uint64_t>(a.count));
      if (!a.at) {
        w.bytes(a.data.data(), a.count * sizeof(double));
        continue;
      }
      buffer.resize(4096);
      for (std::size_t i = 0; i < a.count; i += buffer.size()) {
        const std::size_t n = std::min(buffer.size(), a.count - i);
        for (std::size_t k = 0; k < n; ++k)
          buffer[k] = a.at(i + k);
        w.bytes(buffer.data(), n * sizeof(double));
      }
    }
    const std::uint64_t hash = w.hash();
    out.write(reinterpret_cast<const char *>(&hash), sizeof hash);
  });
}

RankFileReader::RankFileReader(std::string file) : file_(std::move(file)) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(file_))
    fail("missing checkpoint file");
  const auto actual = static_cast<std::uint64_t>(fs::file_size(file_));
  {
    // Pass 1: preamble, size and checksum over the whole file, before anything is parsed.
    std::ifstream in(file_, std::ios::binary);
    std::array<char, 8> magic{};
    std::int32_t version = 0;
    std::uint64_t size = 0;
    if (actual < kPreamble)
      fail(fmt::format("not a vtank solver checkpoint file (only {} bytes)", actual));
    in.read(magic.data(), 8);
    in.read(reinterpret_cast<char *>(&version), sizeof version);
    in.read(reinterpret_cast<char *>(&size), sizeof size);
    if (magic != kMagic)
      fail("not a vtank solver checkpoint file (wrong magic bytes)");
    if (version != kFormatVersion)
      fail(fmt::format("checkpoint file format {} is not readable by this vtank (format {})",
                       version, kFormatVersion));
    if (actual < size)
      fail(fmt::format("truncated checkpoint file: {} of {} bytes", actual, size));
    if (actual > size)
      fail(fmt::format("corrupt checkpoint file: {} bytes, its header says {}", actual, size));
    in.seekg(0);
    std::uint64_t h = kFnvBasis;
    std::vector<char> buffer(1 << 20);
    std::uint64_t left = size - 8;
    while (left > 0) {
      const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
      in.read(buffer.data(), static_cast<std::streamsize>(n));
      if (!in)
        fail("read error");
      h = fnv1a(buffer.data(), n, h);
      left -= n;
    }
    std::uint64_t stored = 0;
    in.read(reinterpret_cast<char *>(&stored), sizeof stored);
    if (stored != h)
      fail("checksum mismatch (corrupt checkpoint file)");
    size_ = size;
  }
  in_.open(file_, std::ios::binary);
  in_.seekg(static_cast<std::streamoff>(kPreamble));
  pos_ = kPreamble;
  auto &h = header_;
  h.rank = get<std::int32_t>();
  h.global_cells = get<std::int64_t>();
  h.n_cells = get<std::int64_t>();
  h.n_total_cells = get<std::int64_t>();
  h.n_faces = get<std::int64_t>();
  h.n_internal_faces = get<std::int64_t>();
  h.ids_hash = get<std::uint64_t>();
  h.geometry_hash = get<std::uint64_t>();
  h.steady = get<std::int32_t>();
  h.time = get<double>();
  h.step = get<std::int64_t>();
  h.dt = get<double>();
  h.last_dt = get<double>();
  h.dt_old = get<double>();
  h.n_old = get<std::int32_t>();
  n_arrays_ = get<std::uint64_t>();
  if (h.n_cells < 0 || h.n_total_cells < h.n_cells || h.global_cells < h.n_cells)
    fail("corrupt checkpoint header (cell counts)");
}

template <class T> T RankFileReader::get() {
  T v{};
  take(&v, sizeof v);
  return v;
}

void RankFileReader::take(void *out, std::size_t n) {
  if (n > size_ - 8 - pos_)
    fail("corrupt checkpoint file (an array runs past the end)");
  in_.read(static_cast<char *>(out), static_cast<std::streamsize>(n));
  if (!in_)
    fail("read error");
  pos_ += n;
}

std::pair<std::string, std::uint64_t> RankFileReader::next_array() {
  if (arrays_read_ >= n_arrays_)
    fail("corrupt checkpoint file (fewer arrays than expected)");
  ++arrays_read_;
  const auto len = get<std::uint64_t>();
  if (len > 256)
    fail("corrupt checkpoint file (array name)");
  std::string name(static_cast<std::size_t>(len), '\0');
  take(name.data(), name.size());
  return {name, get<std::uint64_t>()};
}

void RankFileReader::read(const std::string &name, std::span<double> out, std::size_t count) {
  const auto [found, n] = next_array();
  if (found != name)
    fail(fmt::format("expected array '{}', found '{}'", name, found));
  if (n != count || out.size() < count)
    fail(fmt::format("array '{}' holds {} values; this mesh needs {}", name, n, count));
  take(out.data(), count * sizeof(double));
}

void RankFileReader::read(const std::string &name, std::vector<double> &out, std::size_t count) {
  out.resize(count);
  read(name, std::span<double>(out), count);
}

void RankFileReader::skip_rest() {
  while (arrays_read_ < n_arrays_) {
    const auto [name, n] = next_array();
    if (n > (size_ - 8 - pos_) / sizeof(double))
      fail("corrupt checkpoint file (array '" + name + "' runs past the end)");
    in_.seekg(static_cast<std::streamoff>(n * sizeof(double)), std::ios::cur);
    pos_ += n * sizeof(double);
  }
}

void RankFileReader::finish() {
  if (arrays_read_ != n_arrays_ || pos_ != size_ - 8)
    fail(fmt::format("holds {} arrays, {} were expected", n_arrays_, arrays_read_));
}

void RankFileReader::fail(const std::string &message) const {
  throw InputError(SourceLocation{file_, 0, ""}, message);
}

} // namespace vtank::flow::detail
