#include "vtank/core/atomic_file.hpp"

#include "vtank/core/error.hpp"

#include <fstream>
#include <unistd.h>

namespace vtank {

void write_file_atomically(const std::filesystem::path &path,
                           const std::function<void(std::ostream &)> &write) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) {
    std::error_code ignored;
    fs::create_directories(path.parent_path(), ignored);
  }
  fs::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw RunError(path.string() + ": cannot write file");
    }
    try {
      write(out);
    } catch (...) {
      out.close();
      fs::remove(temporary);
      throw;
    }
    out.flush();
    if (!out) {
      fs::remove(temporary);
      throw RunError(path.string() + ": write failed (disk full?)");
    }
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary);
    throw RunError(path.string() + ": cannot replace file: " + error.message());
  }
}

void write_file_atomically(const std::filesystem::path &path, std::string_view content) {
  write_file_atomically(path, [content](std::ostream &out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

} // namespace vtank
