#include "vtank/io/csv_monitor.hpp"

#include "vtank/core/error.hpp"

#include <cstdio>

namespace vtank::io {

CsvMonitor::CsvMonitor(const std::string &path, std::vector<std::string> columns, bool write,
                       bool append)
    : columns_(std::move(columns)), write_(write), path_(path) {
  if (!write_) {
    return;
  }
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    header += (i > 0 ? "," : "") + columns_[i];
  }
  if (append) {
    std::ifstream in(path);
    std::string first;
    if (in && std::getline(in, first)) {
      if (first != header) {
        throw InputError(SourceLocation{path, 1, ""},
                         "cannot continue this monitor file: its columns differ from this "
                         "case's (" +
                             header + "); move it away or write to another folder (-o)");
      }
      out_.open(path, std::ios::app);
      if (!out_) {
        throw RunError("cannot write monitor file " + path);
      }
      return;
    }
  }
  out_.open(path, std::ios::trunc);
  if (!out_) {
    throw RunError("cannot write monitor file " + path);
  }
  out_ << header << '\n' << std::flush;
}

void CsvMonitor::row(std::span<const double> values) {
  if (!write_) {
    return;
  }
  if (values.size() != columns_.size()) {
    throw RunError("monitor " + path_ + ": " + std::to_string(values.size()) + " values for " +
                   std::to_string(columns_.size()) + " columns");
  }
  char buffer[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.17g", values[i]);
    out_ << (i > 0 ? "," : "") << buffer;
  }
  out_ << '\n' << std::flush;
  if (!out_) {
    throw RunError("cannot write monitor file " + path_);
  }
}

} // namespace vtank::io
