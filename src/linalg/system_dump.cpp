#include "vtank/linalg/system_dump.hpp"

#include "vtank/core/error.hpp"

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <fstream>

namespace vtank::linalg {
namespace {

constexpr char magic[16] = "vtank-system-2";

template <class T> void put(std::ofstream &out, std::span<const T> v) {
  const auto n = static_cast<std::int64_t>(v.size());
  out.write(reinterpret_cast<const char *>(&n), sizeof n);
  out.write(reinterpret_cast<const char *>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T> std::vector<T> get(std::ifstream &in, const std::string &path) {
  std::int64_t n = -1;
  in.read(reinterpret_cast<char *>(&n), sizeof n);
  if (!in || n < 0 || n > (std::int64_t{1} << 34))
    throw RunError("read_system: " + path + " is truncated or not a vtank system file");
  std::vector<T> v(static_cast<std::size_t>(n));
  in.read(reinterpret_cast<char *>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  if (!in)
    throw RunError("read_system: " + path + " is truncated");
  return v;
}

} // namespace

void write_system(const std::string &path, const CsrMatrix &a, std::span<const double> diag,
                  std::span<const double> b, std::span<const double> x,
                  std::array<bool, 3> active) {
  const auto &p = a.pattern();
  if (p.is_distributed() || p.n_halo() > 0)
    throw RunError("write_system: serial matrices only");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(magic, sizeof magic);
  const auto n3 = 3 * static_cast<std::size_t>(p.n_rows());
  put(out, p.row_ptr());
  put(out, p.local_cols());
  put(out, a.values());
  put(out, diag.first(n3));
  put(out, b.first(n3));
  put(out, x.first(n3));
  const std::int32_t flags[3] = {active[0], active[1], active[2]};
  put(out, std::span<const std::int32_t>(flags, 3));
  if (!out)
    throw RunError("write_system: cannot write " + path);
}

DumpedSystem read_system(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  char head[sizeof magic] = {};
  in.read(head, sizeof head);
  if (!in || std::string(head) != magic)
    throw RunError("read_system: " + path + " is not a vtank system file");
  const auto rp = get<Position>(in, path);
  const auto cols = get<Index>(in, path);
  const auto vals = get<double>(in, path);
  DumpedSystem s;
  s.diag = get<double>(in, path);
  s.b = get<double>(in, path);
  s.x = get<double>(in, path);
  const auto flags = get<std::int32_t>(in, path);
  if (flags.size() != 3)
    throw RunError("read_system: " + path + ": no component flags");
  for (std::size_t k = 0; k < 3; ++k)
    s.active[k] = flags[k] != 0;
  const auto n = static_cast<Index>(rp.empty() ? 0 : rp.size() - 1);
  if (rp.empty() || cols.size() != vals.size() || s.diag.size() != 3 * rp.size() - 3 ||
      s.b.size() != s.diag.size() || s.x.size() != s.diag.size())
    throw RunError("read_system: " + path + ": inconsistent sizes");
  std::vector<Index> owner, neighbour;
  for (Index i = 0; i < n; ++i)
    for (auto k = rp[static_cast<std::size_t>(i)]; k < rp[static_cast<std::size_t>(i) + 1]; ++k)
      if (cols[static_cast<std::size_t>(k)] > i)
        owner.push_back(i), neighbour.push_back(cols[static_cast<std::size_t>(k)]);
  s.pattern = std::make_shared<CsrPattern>(n, owner, neighbour);
  if (s.pattern->nnz() != static_cast<std::int64_t>(vals.size()))
    throw RunError("read_system: " + path + ": the pattern is not structurally symmetric");
  s.a = std::make_unique<CsrMatrix>(s.pattern);
  auto v = s.a->values();
  std::copy(vals.begin(), vals.end(), v.begin());
  return s;
}

std::string dump_path_for_this_call() {
  static const char *env = std::getenv("VTANK_LINALG_DUMP");
  static std::atomic<long> calls{0};
  if (env == nullptr)
    return "";
  const std::string spec(env);
  const auto colon = spec.rfind(':');
  const long wanted = colon == std::string::npos ? 1 : std::atol(spec.c_str() + colon + 1);
  return ++calls == wanted ? spec.substr(0, colon) : "";
}

} // namespace vtank::linalg
