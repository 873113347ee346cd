#pragma once
/// Internal: the binary rank file of a solver checkpoint (solver_checkpoint.hpp). Native-endian
/// fixed-size header, then named arrays of doubles (u64 name length, name, u64 count, values),
/// then the FNV-1a 64-bit hash of every preceding byte. The header records the total file
/// size, so a truncated file is told apart from a corrupt one.
#include "vtank/mesh/poly_mesh.hpp"

#include <cstdint>
#include <fstream>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace vtank::flow::detail {

inline constexpr int kFormatVersion = 1;

/// Header of one rank file: mesh fingerprint of the rank's part and the time state.
struct CheckpointHeader {
  std::int32_t rank = 0;
  std::int64_t global_cells = 0, n_cells = 0, n_total_cells = 0, n_faces = 0, n_internal_faces = 0;
  std::uint64_t ids_hash = 0;      ///< FNV-1a of the global cell ids (decomposition)
  std::uint64_t geometry_hash = 0; ///< FNV-1a of centres, volumes, face areas (bit patterns)
  std::int32_t steady = 0;
  double time = 0.0;
  std::int64_t step = 0;
  double dt = 0.0, last_dt = 0.0, dt_old = 0.0; ///< next, last and second-last Δt [s]
  std::int32_t n_old = 0;                       ///< old time levels saved (0 or 1)
};

/// Counts and hashes of this rank's part of `mesh` (collective: the global cell count).
[[nodiscard]] CheckpointHeader fingerprint(const mesh::PolyMesh &mesh);

/// InputError naming `file` and what differs between the saved and the current fingerprint.
void check_same_mesh(const CheckpointHeader &saved, const CheckpointHeader &now, int rank,
                     const std::string &file);

/// One array of a rank file: stored values, or `count` values computed by `at(i)` (streamed
/// through a small buffer, so that e.g. cell centres need no copy of their own).
struct ArrayOut {
  std::string name;
  std::span<const double> data;
  std::size_t count = 0;
  std::function<double(std::size_t)> at;
  ArrayOut(std::string n, std::span<const double> d)
      : name(std::move(n)), data(d), count(d.size()) {}
  ArrayOut(std::string n, std::size_t size, std::function<double(std::size_t)> f)
      : name(std::move(n)), count(size), at(std::move(f)) {}
};

/// Writes one rank file atomically (temporary file + rename); RunError on I/O failure.
void write_rank_file(const std::string &file, const CheckpointHeader &header,
                     const std::vector<ArrayOut> &arrays);

/// Reads a rank file in order. The constructor checks magic, version, size (truncation) and
/// checksum (corruption) before anything is parsed; every failure is an InputError naming the
/// file.
class RankFileReader {
public:
  explicit RankFileReader(std::string file);
  [[nodiscard]] const CheckpointHeader &header() const { return header_; }
  /// The next array, which must be called `name` and hold `count` values, into `out`.
  void read(const std::string &name, std::span<double> out, std::size_t count);
  void read(const std::string &name, std::vector<double> &out, std::size_t count);
  /// Skips the remaining arrays.
  void skip_rest();
  /// Checks that every array was read (the checksum follows).
  void finish();
  [[noreturn]] void fail(const std::string &message) const;

private:
  std::pair<std::string, std::uint64_t> next_array();
  template <class T> T get();
  void take(void *out, std::size_t n);
  std::string file_;
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0, n_arrays_ = 0, arrays_read_ = 0;
  CheckpointHeader header_;
};

} // namespace vtank::flow::detail
