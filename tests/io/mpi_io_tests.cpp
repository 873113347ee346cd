// Parallel VTK output and checkpoint/restart on the ranks of MPI_COMM_WORLD.
#include "vtank/core/error.hpp"
#include "vtank/io/checkpoint.hpp"
#include "vtank/io/vtk_writer.hpp"
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/partition.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vtank::io {
namespace {

namespace fs = std::filesystem;

// A folder shared by all ranks (named by rank 0's pid, broadcast).
std::string shared_dir(const par::Communicator &comm, const std::string &name) {
  std::vector<std::int64_t> pid{comm.is_root() ? static_cast<std::int64_t>(::getpid()) : 0};
  comm.broadcast(std::span<std::int64_t>(pid));
  const auto dir = fs::temp_directory_path() / (name + "_" + std::to_string(pid[0]));
  if (comm.is_root()) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  comm.barrier();
  return dir.string();
}

TEST(ParallelIo, PvtuListsOnePiecePerRank) {
  const auto comm = par::Communicator::world();
  const auto local =
      mesh::distribute(mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {6, 6, 6}), comm);
  std::vector<double> p(static_cast<std::size_t>(local.n_cells()), 1.0 * comm.rank());
  const std::string dir = shared_dir(comm, "vtank_pvtu");
  const std::string written = write_parallel_vtu(local, comm, dir + "/flow_0001", {{"p", 1, p}});
  if (comm.is_serial()) {
    EXPECT_EQ(written, dir + "/flow_0001.vtu");
  } else {
    EXPECT_EQ(written, dir + "/flow_0001.pvtu");
    if (comm.is_root()) {
      std::ifstream in(written);
      std::stringstream ss;
      ss << in.rdbuf();
      for (int r = 0; r < comm.size(); ++r) {
        EXPECT_NE(ss.str().find("<Piece Source=\"flow_0001_" + std::to_string(r) + ".vtu\"/>"),
                  std::string::npos);
        EXPECT_TRUE(fs::exists(dir + "/flow_0001_" + std::to_string(r) + ".vtu"));
      }
    }
  }
  comm.barrier();
  if (comm.is_root()) {
    fs::remove_all(dir);
  }
}

TEST(ParallelIo, CheckpointRestartsBitIdenticallyOnEveryRank) {
  const auto comm = par::Communicator::world();
  const auto local =
      mesh::distribute(mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {5, 4, 3}), comm);
  Checkpoint cp;
  cp.time = 1.5;
  cp.step = 7;
  std::vector<double> field(static_cast<std::size_t>(local.n_cells()));
  for (Index c = 0; c < local.n_cells(); ++c) {
    field[static_cast<std::size_t>(c)] = std::exp(-0.1 * static_cast<double>(local.global_cell(c)));
  }
  cp.arrays = {{"T", field}};
  const std::string dir = shared_dir(comm, "vtank_restart") + "/checkpoint";
  write_checkpoint(dir, comm, local, cp);
  const Checkpoint back = read_checkpoint(dir, comm, local);
  EXPECT_EQ(back.step, 7);
  ASSERT_EQ(back.array("T").size(), field.size());
  EXPECT_EQ(std::memcmp(back.array("T").data(), field.data(), field.size() * sizeof(double)), 0);
  comm.barrier();
  if (comm.is_root()) {
    fs::remove_all(fs::path(dir).parent_path());
  }
}

} // namespace
} // namespace vtank::io
