#include "vtank/linalg/solver_options.hpp"

#include "vtank/core/config/schema_support.hpp"
#include "vtank/core/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace vtank::linalg {
namespace {

std::string join(const std::vector<std::string> &names) {
  std::string out;
  for (const auto &n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

void check_choice(const std::string &value, const std::vector<std::string> &choices,
                  const std::string &key) {
  if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
    throw InputError(SourceLocation{"", 0, key},
                     "unknown value '" + value + "' (valid: " + join(choices) + "; did you mean '" +
                         nearest_name(value, choices) + "'?)");
  }
}

double parse_double(const std::string &text, const std::string &key) {
  double v = 0.0;
  const auto *end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw InputError(SourceLocation{"", 0, key}, "expected a number, got '" + text + "'");
  }
  return v;
}

int parse_int(const std::string &text, const std::string &key) {
  int v = 0;
  const auto *end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end) {
    throw InputError(SourceLocation{"", 0, key}, "expected an integer, got '" + text + "'");
  }
  return v;
}

} // namespace

std::string nearest_name(const std::string &word, const std::vector<std::string> &choices) {
  // The case-file machinery's edit distance; a far-off word still gets the closest choice.
  std::string best;
  std::size_t best_distance = static_cast<std::size_t>(-1);
  for (const auto &choice : choices) {
    const std::size_t distance = config::edit_distance(word, choice);
    if (distance < best_distance) {
      best_distance = distance;
      best = choice;
    }
  }
  return best;
}

const std::vector<std::string> &SolverOptions::solver_names() {
  static const std::vector<std::string> names{"cg", "bicgstab", "gmres", "direct", "symgs", "amg"};
  return names;
}

const std::vector<std::string> &SolverOptions::preconditioner_names() {
  static const std::vector<std::string> names{"boomeramg", "gamg", "bjacobi_ilu", "ilu",
                                              "jacobi",    "none", "amg",         "dilu"};
  return names;
}

void SolverOptions::validate(const std::string &key_path) const {
  check_choice(solver, solver_names(), key_path + ".solver");
  check_choice(preconditioner, preconditioner_names(), key_path + ".preconditioner");
  auto bad = [&](const std::string &key, const std::string &what) {
    throw InputError(SourceLocation{"", 0, key_path + "." + key}, what);
  };
  if (preconditioner == "amg" && solver != "cg" && solver != "amg" && solver != "symgs")
    bad("preconditioner", "'amg' (vtank's own aggregation AMG) preconditions solver = cg only "
                          "(or use solver = amg for AMG cycles alone)");
  if (preconditioner == "dilu" && solver != "bicgstab")
    bad("preconditioner", "'dilu' (vtank's own diagonal incomplete LU) preconditions "
                          "solver = bicgstab only");
  if (!(tolerance >= 0.0))
    bad("tolerance", "must be >= 0");
  if (!(rel_tol >= 0.0 && rel_tol < 1.0))
    bad("rel_tol", "must be in [0, 1)");
  if (tolerance == 0.0 && rel_tol == 0.0)
    bad("tolerance", "tolerance and rel_tol are both 0");
  if (max_iter < 1)
    bad("max_iter", "must be >= 1");
  if (min_iter < 0 || min_iter > max_iter)
    bad("min_iter", "must be in [0, max_iter]");
  if (gmres_restart < 1)
    bad("gmres_restart", "must be >= 1");
  if (n_sweeps < 1)
    bad("n_sweeps", "must be >= 1");
  if (reuse_preconditioner < 0)
    bad("reuse_preconditioner", "must be >= 0");
}

SolverOptions SolverOptions::from_map(const std::map<std::string, std::string> &values,
                                      const std::string &key_path) {
  static const std::vector<std::string> keys{
      "solver",        "preconditioner",       "tolerance", "rel_tol", "max_iter", "min_iter",
      "gmres_restart", "reuse_preconditioner", "n_sweeps"};
  SolverOptions o;
  for (const auto &[key, value] : values) {
    const std::string path = key_path + "." + key;
    if (key == "solver")
      o.solver = value;
    else if (key == "preconditioner")
      o.preconditioner = value;
    else if (key == "tolerance")
      o.tolerance = parse_double(value, path);
    else if (key == "rel_tol")
      o.rel_tol = parse_double(value, path);
    else if (key == "max_iter")
      o.max_iter = parse_int(value, path);
    else if (key == "min_iter")
      o.min_iter = parse_int(value, path);
    else if (key == "gmres_restart")
      o.gmres_restart = parse_int(value, path);
    else if (key == "reuse_preconditioner")
      o.reuse_preconditioner = parse_int(value, path);
    else if (key == "n_sweeps")
      o.n_sweeps = parse_int(value, path);
    else {
      throw InputError(SourceLocation{"", 0, path},
                       "unknown solver option '" + key + "' (valid: " + join(keys) +
                           "; did you mean '" + nearest_name(key, keys) + "'?)");
    }
  }
  o.validate(key_path);
  return o;
}

bool SolverOptions::uses_petsc() const {
  return solver != "symgs" && solver != "amg" && !(solver == "cg" && preconditioner == "amg") &&
         !uses_own_bicgstab();
}

bool SolverOptions::uses_own_bicgstab() const {
  return solver == "bicgstab" && (preconditioner == "ilu" || preconditioner == "dilu");
}

SolverOptions SolverOptions::symmetric_default() {
  SolverOptions o;
  o.preconditioner = "amg"; // vtank's own AMG: faster than BoomerAMG here, no PETSc
  return o;
}

SolverOptions SolverOptions::asymmetric_default() {
  SolverOptions o;
  o.solver = "bicgstab";
  o.preconditioner = "bjacobi_ilu";
  o.tolerance = 1e-8;
  return o;
}

} // namespace vtank::linalg
