#pragma once
/// Fingerprint of a matrix value array: decides whether a matrix handed in again has the values a
/// preconditioner was built from.
#include <cstdint>
#include <span>

namespace vtank::linalg {

/// 64-bit fingerprint of a value array (four interleaved FNV-1a lanes over the bit patterns). A
/// collision could only keep a stale preconditioner (the operator itself is always current).
std::uint64_t fingerprint(std::span<const double> v);

} // namespace vtank::linalg
