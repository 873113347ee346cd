// Checkpoint/restart of IncompressibleSolver (flow/restart/solver_checkpoint.hpp): K steps in one
// run equal K/2 steps + checkpoint + restart + K/2 steps bit-for-bit (PIMPLE BDF2 with fixed and
// adaptive Δt, steady SIMPLE); bad checkpoints (truncated, corrupt, other mesh, missing,
// steady/transient) are InputErrors naming the file and what is wrong. (A Δt changed on restart:
// slow_restart_time_step.cpp.)
#include "restart_fixtures.hpp"
#include "solver_fixtures.hpp"
#include "vtank/core/error.hpp"
#include "vtank/flow/restart/solver_checkpoint.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace vtank;
using namespace vtank::flow;
namespace fs = std::filesystem;

namespace {

std::string temp_dir(const std::string &name) {
  return test::restart_temp_dir("vtank_restart_test", name);
}

SolverSettings pimple(double dt, double max_courant) {
  SolverSettings s;
  s.algorithm = Algorithm::pimple;
  s.time_scheme = "bdf2";
  s.dt = dt;
  s.max_courant = max_courant;
  s.n_outer = 3;
  s.n_correctors = 2;
  s.relax_u = 0.8;
  s.relax_p = 0.9;
  s.convection = "linear";
  s.momentum_solver.solver = "symgs";
  s.pressure_solver.solver = "cg";
  s.pressure_solver.preconditioner = "amg";
  return test::tight(s);
}

bool same_bits(const void *a, const void *b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

/// u, p and the fluxes of two solvers on the same mesh are bit-for-bit equal (owned cells).
void expect_identical(const IncompressibleSolver &a, const IncompressibleSolver &b) {
  const auto nc = static_cast<std::size_t>(a.fv_mesh().mesh().n_cells());
  EXPECT_TRUE(
      same_bits(a.velocity().values().data(), b.velocity().values().data(), nc * sizeof(Vec3)));
  EXPECT_TRUE(
      same_bits(a.pressure().values().data(), b.pressure().values().data(), nc * sizeof(double)));
  ASSERT_EQ(a.flux().size(), b.flux().size());
  EXPECT_TRUE(same_bits(a.flux().data(), b.flux().data(), a.flux().size() * sizeof(double)));
  EXPECT_EQ(a.step(), b.step());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.dt(), b.dt());
}

void transient_restart_is_bit_identical(double max_courant) {
  const auto mesh = mesh::channel_2d(2.0, 1.0, 16, 8, 1.0, 0.1);
  const fv::FvMesh fv(mesh);
  const auto settings = pimple(0.02, max_courant);
  const int k = 8;
  IncompressibleSolver full(fv, 0.02, test::impulsive_channel_boundaries(), settings);
  full.initialise_fluxes();
  for (int i = 0; i < k; ++i)
    full.advance();
  IncompressibleSolver first(fv, 0.02, test::impulsive_channel_boundaries(), settings);
  first.initialise_fluxes();
  for (int i = 0; i < k / 2; ++i)
    first.advance();
  const std::string dir = temp_dir("pimple") + "/step_4";
  write_solver_checkpoint(dir, first, "[mesh]\ngenerator = \"channel\"\n");
  IncompressibleSolver second(fv, 0.02, test::impulsive_channel_boundaries(), settings);
  restore_solver_checkpoint(dir, second);
  EXPECT_EQ(second.step(), k / 2);
  EXPECT_EQ(second.time(), first.time());
  for (int i = 0; i < k / 2; ++i)
    second.advance();
  expect_identical(full, second);
  const auto info = read_checkpoint_info(dir);
  EXPECT_EQ(info.step, k / 2);
  EXPECT_EQ(info.ranks, 1);
  EXPECT_FALSE(info.steady);
  EXPECT_NE(info.mesh_table.find("channel"), std::string::npos);
}

} // namespace

TEST(Restart, PimpleBdf2FixedStepIsBitIdentical) { transient_restart_is_bit_identical(0.0); }

TEST(Restart, PimpleBdf2AdaptiveStepIsBitIdentical) {
  // The adapted Δt (max Co 0.6, growth ≤ 1.2×) and the last two Δt of variable-step BDF2.
  transient_restart_is_bit_identical(0.6);
}

TEST(Restart, SteadySimpleIsBitIdentical) {
  const auto mesh = test::square(1.0, 12);
  const fv::FvMesh fv(mesh);
  SolverSettings s;
  s.algorithm = Algorithm::simple;
  s.relax_u = 0.7;
  s.relax_p = 0.3;
  s.reference_point = Vec3(0.5, 0.5, 0.05);
  s.momentum_solver.solver = "symgs";
  s.pressure_solver.solver = "cg";
  s.pressure_solver.preconditioner = "amg";
  s = test::tight(s);
  IncompressibleSolver full(fv, 0.01, test::cavity_boundaries(1.0), s);
  full.initialise_fluxes();
  for (int i = 0; i < 30; ++i)
    full.advance();
  IncompressibleSolver first(fv, 0.01, test::cavity_boundaries(1.0), s);
  first.initialise_fluxes();
  for (int i = 0; i < 15; ++i)
    first.advance();
  const std::string dir = temp_dir("simple") + "/step_15";
  write_solver_checkpoint(dir, first, "");
  IncompressibleSolver second(fv, 0.01, test::cavity_boundaries(1.0), s);
  restore_solver_checkpoint(dir, second);
  EXPECT_EQ(second.step(), 15);
  for (int i = 0; i < 15; ++i)
    second.advance();
  expect_identical(full, second);
}

namespace {

/// The InputError message of restoring `dir` into a fresh solver on `mesh`.
std::string restore_error(const std::string &dir, const mesh::PolyMesh &mesh, bool steady) {
  const fv::FvMesh fv(mesh);
  SolverSettings s = pimple(0.02, 0.0);
  if (steady) {
    s.algorithm = Algorithm::simple;
    s.reference_point = Vec3(0.5, 0.5, 0.05);
  }
  IncompressibleSolver solver(fv, 0.01, test::cavity_boundaries(1.0), s);
  try {
    restore_solver_checkpoint(dir, solver);
  } catch (const InputError &e) {
    return e.what();
  }
  return "no error";
}

} // namespace

TEST(Restart, BadCheckpointsAreInputErrorsNamingTheFile) {
  const auto mesh = test::square(1.0, 8);
  const fv::FvMesh fv(mesh);
  IncompressibleSolver solver(fv, 0.01, test::cavity_boundaries(1.0), pimple(0.02, 0.0));
  solver.initialise_fluxes();
  solver.advance();
  const std::string root = temp_dir("bad");
  const std::string good = root + "/good";
  write_solver_checkpoint(good, solver, "");
  const std::string file = good + "/rank_0.bin";
  EXPECT_EQ(restore_error(good, mesh, false), "no error");

  // Other mesh (counts), other mesh (same counts, moved points), steady case.
  EXPECT_EQ(restore_error(good, test::square(1.0, 9), false)
                .rfind(file + ": written for another "
                              "mesh: 64 cells",
                       0),
            0u);
  EXPECT_NE(restore_error(good, test::square(1.1, 8), false)
                .find("written for another mesh with the same cell and face counts"),
            std::string::npos);
  EXPECT_EQ(restore_error(good, mesh, true),
            file + ": written by a transient run; this case is steady");

  // Truncated: the header's file size tells it from corruption.
  const std::string cut = root + "/cut";
  fs::copy(good, cut);
  const auto size = fs::file_size(cut + "/rank_0.bin");
  fs::resize_file(cut + "/rank_0.bin", size - 100);
  EXPECT_EQ(restore_error(cut, mesh, false),
            cut + "/rank_0.bin: truncated checkpoint file: " + std::to_string(size - 100) + " of " +
                std::to_string(size) + " bytes");

  // One flipped byte in the middle of the arrays.
  const std::string bad = root + "/corrupt";
  fs::copy(good, bad);
  {
    std::fstream f(bad + "/rank_0.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2));
    const char x = 0x5a;
    f.write(&x, 1);
  }
  EXPECT_EQ(restore_error(bad, mesh, false),
            bad + "/rank_0.bin: checksum mismatch (corrupt checkpoint file)");

  // No manifest (an interrupted write leaves only <name>.partial), no directory.
  const std::string partial = root + "/partial";
  fs::copy(good, partial);
  fs::remove(partial + "/manifest.toml");
  EXPECT_EQ(restore_error(partial, mesh, false),
            partial + "/manifest.toml: not a complete checkpoint (manifest.toml is missing)");
  EXPECT_EQ(restore_error(root + "/none", mesh, false),
            root + "/none: no such checkpoint directory");
}

TEST(Restart, CheckpointSeriesKeepsTheLastTwo) {
  const auto mesh = test::square(1.0, 4);
  const fv::FvMesh fv(mesh);
  IncompressibleSolver solver(fv, 0.01, test::cavity_boundaries(1.0), pimple(0.02, 0.0));
  solver.initialise_fluxes();
  const std::string folder = temp_dir("series");
  for (int i = 1; i <= 4; ++i) {
    solver.advance();
    write_solver_checkpoint(checkpoint_path(folder, i), solver, "");
    prune_checkpoints(folder, 2, true);
  }
  fs::create_directories(folder + "/checkpoints/step_00000009.partial"); // interrupted write
  EXPECT_EQ(latest_checkpoint(folder), checkpoint_path(folder, 4));
  prune_checkpoints(folder, 2, true);
  EXPECT_FALSE(fs::exists(folder + "/checkpoints/step_00000009.partial"));
  EXPECT_FALSE(fs::exists(checkpoint_path(folder, 2)));
  EXPECT_TRUE(fs::exists(checkpoint_path(folder, 3)));
  EXPECT_EQ(read_checkpoint_info(latest_checkpoint(folder)).step, 4);
}
