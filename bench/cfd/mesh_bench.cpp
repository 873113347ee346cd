// Mesh-layer timings: block generation of an n³ hex box (OpenFOAM ordering + geometry), quality
// check, METIS partitioning, local-mesh extraction, and reading an OpenFOAM polyMesh.
//   mesh_bench [n=100] [parts=4] [foam_case]
// Prints one "name seconds" line per step (best of 2). Compare with bench/cfd/mesh_vs_openfoam.sh.
#include "vtank/mesh/block_mesh.hpp"
#include "vtank/mesh/foam_mesh.hpp"
#include "vtank/mesh/mesh_quality.hpp"
#include "vtank/mesh/partition.hpp"

#include <chrono>
#include <cstdio>
#include <string>

namespace {

template <class F> double best_of_two(F &&f) {
  double best = 1e300;
  for (int i = 0; i < 2; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
  }
  return best;
}

} // namespace

int main(int argc, char **argv) {
  using namespace vtank;
  const Index n = argc > 1 ? std::stoi(argv[1]) : 100;
  const int parts = argc > 2 ? std::stoi(argv[2]) : 4;
  mesh::PolyMesh box;
  std::printf("box_mesh_%d^3 %.3f\n", n, best_of_two([&] {
                box = mesh::box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1), {n, n, n});
              }));
  std::printf("cells %d faces %d\n", box.n_cells(), box.n_faces());
  std::printf("check_mesh_quality %.3f\n",
              best_of_two([&] { (void)mesh::check_mesh_quality(box); }));
  std::vector<int> part;
  std::printf("metis_%d_parts %.3f\n", parts,
              best_of_two([&] { part = mesh::partition_cells(box, parts); }));
  const auto comm = par::Communicator::serial();
  std::printf("extract_local_mesh_rank0 %.3f\n",
              best_of_two([&] { (void)mesh::extract_local_mesh(box, part, comm); }));
  if (argc > 3) {
    mesh::PolyMesh m;
    std::printf("read_foam_mesh %.3f\n", best_of_two([&] { m = mesh::read_foam_mesh(argv[3]); }));
    std::printf("read_cells %d\n", m.n_cells());
  }
  return 0;
}
