#pragma once
/// CSV monitor files (forces, residuals, probes): one header line, one row per call, flushed
/// after each row so that a running case can be watched and a crash loses nothing written.
/// Only the root rank writes; other ranks' calls are no-ops.
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace vtank::io {

class CsvMonitor {
public:
  /// Opens (truncates) `path` and writes the header; `write` false makes every call a no-op
  /// (pass comm.is_root()). Throws RunError when the file cannot be opened.
  CsvMonitor(const std::string &path, std::vector<std::string> columns, bool write = true,
             bool append = false);
  /// `append`: continue an existing file (a restart): rows are added after its content, whose
  /// header must equal `columns` (InputError naming the file otherwise); a missing or empty
  /// file starts with the header.
  /// Appends one row (17 significant digits); the size must match the columns.
  void row(std::span<const double> values);
  [[nodiscard]] const std::vector<std::string> &columns() const { return columns_; }

private:
  std::ofstream out_;
  std::vector<std::string> columns_;
  bool write_;
  std::string path_;
};

} // namespace vtank::io
