// libFuzzer harness for the OpenFOAM file parser: header, then the list kinds of a polyMesh
// (selected by the first input byte). Bad input must raise InputError, never crash.
#include "vtank/core/error.hpp"
#include "vtank/mesh/foam_stream.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  try {
    auto s = vtank::mesh::FoamStream::from_text(
        std::string(reinterpret_cast<const char *>(data) + 1, size - 1), "fuzz");
    switch (data[0] % 4) {
    case 0:
      (void)s.read_label_list();
      break;
    case 1:
      (void)s.read_vector_list();
      break;
    case 2: {
      std::vector<vtank::Index> offsets;
      std::vector<vtank::Index> points;
      s.read_faces(offsets, points);
      break;
    }
    default:
      while (!s.at_end()) {
        (void)s.read_word();
        s.skip_value();
      }
    }
  } catch (const vtank::InputError &) {
  }
  return 0;
}
