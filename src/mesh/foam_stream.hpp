#pragma once
/// Reader of OpenFOAM's file format (FoamFile header, ASCII and binary lists, dictionaries),
/// optionally gzip-compressed. Errors are InputErrors with file and line.
#include "vtank/core/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vtank::mesh {

class FoamStream {
public:
  /// Reads `path`, or `path`.gz when `path` does not exist; parses the FoamFile header.
  /// Throws InputError("<path>: missing ...") when neither exists.
  FoamStream(const std::string &path, const std::string &what);
  /// Parses text already in memory (for tests and fuzzing); `name` is used in messages.
  static FoamStream from_text(std::string text, std::string name);

  [[nodiscard]] bool is_binary() const { return binary_; }
  [[nodiscard]] const std::string &foam_class() const { return class_; }
  [[nodiscard]] const std::string &file() const { return file_; }

  /// Next token is a list: `N (items)`, `N{value}` or (binary) `N (raw bytes)`.
  std::vector<Index> read_label_list();
  std::vector<Vec3> read_vector_list();
  std::vector<std::uint8_t> read_bool_list();
  /// faceList (`N (k(a b c) ...)`) or faceCompactList (offsets list then points list).
  void read_faces(std::vector<Index> &offsets, std::vector<Index> &points);

  /// Skips white space and comments; true at end of input.
  bool at_end();
  /// Consumes `c` or throws "expected 'c'".
  void expect(char c);
  /// Next non-space character without consuming it ('\0' at the end).
  char peek();
  /// An integer token.
  std::int64_t read_integer();
  /// Consumes `c` if it is next.
  bool accept(char c);
  /// A word (identifier, possibly quoted, or a number as text).
  std::string read_word();
  /// Skips one dictionary value up to and including the ';' at the same nesting depth.
  void skip_value();
  /// Skips an entire `{ ... }` or `( ... )` block whose opener is next.
  void skip_block();
  /// The lines of the current position, for messages.
  [[nodiscard]] int line() const { return line_; }
  [[noreturn]] void fail(const std::string &message) const;

private:
  FoamStream() = default;
  void parse_header();
  void skip_space();
  double read_scalar();
  void read_raw(void *out, std::size_t bytes);
  std::int64_t read_raw_label();
  double read_raw_scalar();
  // Reads a list count; returns false and sets `uniform` for the N{value} form.
  std::size_t read_count(bool &uniform);

  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::string file_;
  std::string class_;
  bool binary_ = false;
  int label_bytes_ = 4;
  int scalar_bytes_ = 8;
};

} // namespace vtank::mesh
