// Linear-solver options read from a case file through the declared schema.
#include "vtank/core/config/document.hpp"
#include "vtank/linalg/solver_options.hpp"

#include <gtest/gtest.h>

namespace vtank::linalg {
namespace {

std::string error_of(const std::string &text) {
  try {
    const auto doc = config::Document::parse_string(text, "case.toml");
    (void)solver_options_schema().parse(doc.root().table("solvers").table("p"));
  } catch (const InputError &error) {
    return error.what();
  }
  return "no error";
}

TEST(SolverOptionsSchema, ReadsTableAndFillsDefaults) {
  const auto doc = config::Document::parse_string(
      "[solvers.p]\nsolver = \"gmres\"\npreconditioner = \"gamg\"\nrel_tol = 0.01\n", "case.toml");
  const SolverOptions o = solver_options_schema().parse(doc.root().table("solvers").table("p"));
  EXPECT_EQ(o.solver, "gmres");
  EXPECT_EQ(o.preconditioner, "gamg");
  EXPECT_DOUBLE_EQ(o.rel_tol, 0.01);
  EXPECT_DOUBLE_EQ(o.tolerance, 1e-6);
  EXPECT_EQ(o.max_iter, 1000);
  EXPECT_NO_THROW(o.validate("solvers.p"));
}

TEST(SolverOptionsSchema, BadValuesNameFileLineAndKey) {
  EXPECT_EQ(error_of("[solvers.p]\npreconditioner = \"jacoby\"\n"),
            "case.toml:2: solvers.p.preconditioner: value 'jacoby' is not allowed; allowed values: "
            "boomeramg, gamg, bjacobi_ilu, ilu, jacobi, none, amg, dilu, did you mean 'jacobi'?");
  EXPECT_EQ(error_of("[solvers.p]\ntolerence = 1e-8\n"),
            "case.toml:2: solvers.p.tolerence: unknown key 'tolerence', did you mean 'tolerance'?");
  EXPECT_EQ(error_of("[solvers.p]\ntolerance = 0\nrel_tol = 0\n"),
            "case.toml:2: solvers.p.tolerance: tolerance and rel_tol are both 0: the solve could "
            "never stop");
  EXPECT_EQ(error_of("[solvers.p]\nmax_iter = 0\n"),
            "case.toml:2: solvers.p.max_iter: value 0 is out of range, must be >= 1");
}

TEST(SolverOptionsSchema, SmootherWithAnExplicitPreconditionerIsAnError) {
  EXPECT_EQ(error_of("[solvers.p]\nsolver = \"symgs\"\npreconditioner = \"ilu\"\n"),
            "case.toml:3: solvers.p.preconditioner: solver = symgs takes no preconditioner ('ilu' "
            "would be ignored); remove the key or set \"none\"");
  EXPECT_EQ(error_of("[solvers.p]\nsolver = \"amg\"\npreconditioner = \"boomeramg\"\n"),
            "case.toml:3: solvers.p.preconditioner: solver = amg takes no preconditioner "
            "('boomeramg' would be ignored); remove the key or set \"none\"");
  // The schema default (boomeramg) and an explicit "none" are fine.
  for (const char *text : {"[solvers.U]\nsolver = \"symgs\"\n",
                           "[solvers.U]\nsolver = \"symgs\"\npreconditioner = \"none\"\n",
                           "[solvers.p]\nsolver = \"amg\"\npreconditioner = \"amg\"\n"}) {
    const auto doc = config::Document::parse_string(text, "case.toml");
    const auto &solvers = doc.root().table("solvers");
    const auto name = solvers.contains("U") ? "U" : "p";
    EXPECT_NO_THROW(solver_options_schema().parse(solvers.table(name))) << text;
  }
}

TEST(SolverOptionsSchema, SmootherWithAMergedDefaultPreconditionerIsAccepted) {
  // A caller that merges its own defaults under the user's keys (as the flow case does for U:
  // bicgstab + bjacobi_ilu) must not make symgs fail: only keys read from the input count.
  // (Nodes copied into such a merged table lose their source position, so a user's explicit
  // preconditioner is not detected through it: the caller checks its user's table with
  // ignored_preconditioner(), as the flow case does; tests/apps/test_cfd.py.)
  const auto doc = config::Document::parse_string("[solvers.U]\nsolver = \"symgs\"\n", "case.toml");
  const auto user = doc.root().table("solvers").table("U");
  toml::table merged{{"solver", "bicgstab"}, {"preconditioner", "bjacobi_ilu"}};
  for (auto &&[key, node] : user.raw())
    merged.insert_or_assign(key, node);
  const auto o = solver_options_schema().parse(user.wrap(merged, user.key_path()));
  EXPECT_EQ(o.solver, "symgs");
  EXPECT_EQ(ignored_preconditioner(o), "solver = symgs takes no preconditioner ('bjacobi_ilu' "
                                       "would be ignored); remove the key or set \"none\"");
  EXPECT_EQ(ignored_preconditioner({.solver = "cg", .preconditioner = "amg"}), "");
}

TEST(SolverOptionsSchema, SmootherAndPreconditionerReuse) {
  const auto doc = config::Document::parse_string(
      "[solvers.U]\nsolver = \"symgs\"\nn_sweeps = 2\n[solvers.p]\nreuse_preconditioner = 4\n",
      "case.toml");
  const SolverOptions u = solver_options_schema().parse(doc.root().table("solvers").table("U"));
  EXPECT_EQ(u.solver, "symgs");
  EXPECT_EQ(u.n_sweeps, 2);
  EXPECT_EQ(u.reuse_preconditioner, 0);
  const SolverOptions p = solver_options_schema().parse(doc.root().table("solvers").table("p"));
  EXPECT_EQ(p.reuse_preconditioner, 4);
  EXPECT_EQ(p.n_sweeps, 1);
  EXPECT_EQ(error_of("[solvers.p]\nn_sweeps = 0\n"),
            "case.toml:2: solvers.p.n_sweeps: value 0 is out of range, must be >= 1");
  EXPECT_NE(error_of("[solvers.p]\nreuse_preconditioner = -1\n").find("reuse_preconditioner"),
            std::string::npos);
  EXPECT_NE(error_of("[solvers.p]\nsolver = \"symgd\"\n").find("did you mean 'symgs'"),
            std::string::npos);
}

} // namespace
} // namespace vtank::linalg
