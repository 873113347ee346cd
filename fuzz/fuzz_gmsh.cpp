// libFuzzer harness: any input must either parse into a valid mesh or raise InputError.
#include "vtank/core/error.hpp"
#include "vtank/mesh/gmsh_mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  try {
    const auto mesh =
        vtank::mesh::parse_gmsh(std::string(reinterpret_cast<const char *>(data), size), "fuzz");
    (void)mesh.n_cells();
  } catch (const vtank::InputError &) {
  }
  return 0;
}
