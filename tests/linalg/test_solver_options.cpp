// Solver options: names are checked, unknown keys/values are InputErrors with a suggestion.
#include "vtank/core/error.hpp"
#include "vtank/linalg/linear_solver.hpp"

#include <gtest/gtest.h>

namespace vtank::linalg {
namespace {

std::string input_error(const std::map<std::string, std::string> &kv) {
  try {
    (void)SolverOptions::from_map(kv, "solvers.p");
  } catch (const InputError &e) {
    return e.what();
  }
  return "";
}

TEST(SolverOptions, ParsesKnownKeys) {
  const auto o = SolverOptions::from_map({{"solver", "gmres"},
                                          {"preconditioner", "gamg"},
                                          {"tolerance", "1e-9"},
                                          {"rel_tol", "0.05"},
                                          {"max_iter", "77"},
                                          {"gmres_restart", "50"}});
  EXPECT_EQ(o.solver, "gmres");
  EXPECT_EQ(o.preconditioner, "gamg");
  EXPECT_DOUBLE_EQ(o.tolerance, 1e-9);
  EXPECT_DOUBLE_EQ(o.rel_tol, 0.05);
  EXPECT_EQ(o.max_iter, 77);
  EXPECT_EQ(o.gmres_restart, 50);
}

TEST(SolverOptions, SmootherAndReuseKeys) {
  const auto o = SolverOptions::from_map(
      {{"solver", "symgs"}, {"n_sweeps", "3"}, {"reuse_preconditioner", "5"}});
  EXPECT_EQ(o.solver, "symgs");
  EXPECT_EQ(o.n_sweeps, 3);
  EXPECT_EQ(o.reuse_preconditioner, 5);
  EXPECT_NE(input_error({{"n_sweeps", "0"}}).find("n_sweeps"), std::string::npos);
  EXPECT_NE(input_error({{"reuse_preconditioner", "-2"}}).find("reuse_preconditioner"),
            std::string::npos);
  EXPECT_NE(input_error({{"reuse_preconditioner", "true"}}).find("expected an integer"),
            std::string::npos);
}

TEST(SolverOptions, UnknownKeyIsInputErrorWithSuggestion) {
  const auto msg = input_error({{"tolerence", "1e-6"}});
  EXPECT_NE(msg.find("solvers.p.tolerence"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'tolerance'"), std::string::npos) << msg;
}

TEST(SolverOptions, UnknownSolverAndPreconditionerNames) {
  auto msg = input_error({{"solver", "bicgstb"}});
  EXPECT_NE(msg.find("did you mean 'bicgstab'"), std::string::npos) << msg;
  msg = input_error({{"preconditioner", "boomerAMG"}});
  EXPECT_NE(msg.find("did you mean 'boomeramg'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("valid: boomeramg, gamg"), std::string::npos) << msg;
}

TEST(SolverOptions, BadNumbersAndRanges) {
  EXPECT_NE(input_error({{"tolerance", "small"}}).find("expected a number"), std::string::npos);
  EXPECT_NE(input_error({{"max_iter", "0"}}).find("max_iter"), std::string::npos);
  EXPECT_NE(input_error({{"rel_tol", "1.5"}}).find("rel_tol"), std::string::npos);
  EXPECT_NE(input_error({{"tolerance", "0"}}).find("both 0"), std::string::npos);
}

TEST(SolverOptions, ConstructorValidates) {
  SolverOptions o;
  o.solver = "pcg";
  EXPECT_THROW(LinearSolver{o}, InputError);
}

TEST(SolverOptions, NearestName) {
  EXPECT_EQ(nearest_name("gmers", SolverOptions::solver_names()), "gmres");
  EXPECT_EQ(nearest_name("jacoby", SolverOptions::preconditioner_names()), "jacobi");
}

} // namespace
} // namespace vtank::linalg
