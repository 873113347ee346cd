#pragma once
/// Writing outputs so that a reader never sees a half-written file and a failed run never
/// destroys the previous result: write to a temporary file in the same folder, then rename.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace vtank {

/// Writes `content` to `path` atomically (RunError naming the path on failure).
void write_file_atomically(const std::filesystem::path &path, std::string_view content);

/// Streams into a temporary file and renames it to `path` when `write` returns normally.
void write_file_atomically(const std::filesystem::path &path,
                           const std::function<void(std::ostream &)> &write);

} // namespace vtank
