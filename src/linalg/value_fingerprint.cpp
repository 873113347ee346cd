#include "vtank/linalg/value_fingerprint.hpp"

#include <cstring>

namespace vtank::linalg {

std::uint64_t fingerprint(std::span<const double> v) {
  std::uint64_t h[4] = {0xcbf29ce484222325ULL, 0x84222325cbf29ce4ULL, 0x9e3779b97f4a7c15ULL,
                        0xc2b2ae3d27d4eb4fULL};
  constexpr std::uint64_t prime = 0x100000001b3ULL;
  const std::size_t n = v.size(), n4 = n / 4 * 4;
  for (std::size_t i = 0; i < n4; i += 4) {
    for (std::size_t l = 0; l < 4; ++l) {
      std::uint64_t b = 0;
      std::memcpy(&b, &v[i + l], sizeof b);
      h[l] = (h[l] ^ b) * prime;
    }
  }
  for (std::size_t i = n4; i < n; ++i) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v[i], sizeof b);
    h[i - n4] = (h[i - n4] ^ b) * prime;
  }
  std::uint64_t r = n;
  for (const auto x : h)
    r = (r ^ x) * prime + (r >> 29);
  return r;
}

} // namespace vtank::linalg
