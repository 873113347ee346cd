#pragma once
/// Binary dump of one vector-equation system (matrix, three diagonals, right sides, initial
/// guess) for offline solver benchmarks (bench/flow/linear_solver_bench.cpp "file" mode).
#include "vtank/linalg/csr_matrix.hpp"

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace vtank::linalg {

/// A serial system as LinearSolver::solve_components takes it (3 values per row in diag, b, x).
struct DumpedSystem {
  std::shared_ptr<const CsrPattern> pattern;
  std::unique_ptr<CsrMatrix> a;
  std::vector<double> diag, b, x;
  std::array<bool, 3> active{}; ///< the components the run solved
};

/// Writes the owned rows of `a` (row offsets, local columns, values), diag/b/x (3 per row) and
/// the active components to `path` (format "vtank-system-2"). Serial patterns only (RunError
/// otherwise, or on I/O failure).
void write_system(const std::string &path, const CsrMatrix &a, std::span<const double> diag,
                  std::span<const double> b, std::span<const double> x, std::array<bool, 3> active);
/// Reads a file of write_system(); the pattern is rebuilt from the couplings i < j, so the CSR
/// layout (sorted columns) and the values are those written. RunError on a malformed file.
DumpedSystem read_system(const std::string &path);

/// solve_components calls dump their system when the environment variable
/// VTANK_LINALG_DUMP=PATH:N is set: the N-th call of the process (1-based) writes PATH.
/// Returns PATH for that call, "" otherwise.
std::string dump_path_for_this_call();

} // namespace vtank::linalg
