#include "vtank/mesh/foam_stream.hpp"

#include "vtank/core/error.hpp"

#include <zlib.h>

#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace vtank::mesh {
namespace {

constexpr std::size_t kMaxUniform = std::size_t{1} << 27;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool is_delim(char c) {
  return is_space(c) || c == '{' || c == '}' || c == '(' || c == ')' || c == ';';
}

std::string read_gzip(const std::string &path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw InputError(SourceLocation{path, 0, ""}, "cannot open gzip file");
  }
  std::string out;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(file, buffer, sizeof buffer)) > 0) {
    out.append(buffer, static_cast<std::size_t>(n));
  }
  const bool failed = n < 0;
  gzclose(file);
  if (failed) {
    throw InputError(SourceLocation{path, 0, ""}, "corrupt gzip data");
  }
  return out;
}

} // namespace

FoamStream::FoamStream(const std::string &path, const std::string &what) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(path)) {
    file_ = path;
    if (path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0) {
      text_ = read_gzip(path);
    } else {
      std::ifstream in(path, std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      text_ = ss.str();
    }
  } else if (fs::is_regular_file(path + ".gz")) {
    file_ = path + ".gz";
    text_ = read_gzip(file_);
  } else {
    throw InputError(SourceLocation{path, 0, ""}, "missing OpenFOAM " + what + " file");
  }
  parse_header();
}

FoamStream FoamStream::from_text(std::string text, std::string name) {
  FoamStream s;
  s.text_ = std::move(text);
  s.file_ = std::move(name);
  s.parse_header();
  return s;
}

void FoamStream::fail(const std::string &message) const {
  throw InputError(SourceLocation{file_, line_, ""}, message);
}

void FoamStream::skip_space() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_space(c)) {
      ++pos_;
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') {
        ++pos_;
      }
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
      const auto end = text_.find("*/", pos_ + 2);
      if (end == std::string::npos) {
        fail("unterminated comment");
      }
      for (std::size_t i = pos_; i < end; ++i) {
        line_ += text_[i] == '\n' ? 1 : 0;
      }
      pos_ = end + 2;
    } else {
      return;
    }
  }
}

bool FoamStream::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

char FoamStream::peek() {
  skip_space();
  return pos_ < text_.size() ? text_[pos_] : '\0';
}

bool FoamStream::accept(char c) {
  skip_space();
  if (pos_ < text_.size() && text_[pos_] == c) {
    ++pos_;
    return true;
  }
  return false;
}

void FoamStream::expect(char c) {
  if (!accept(c)) {
    if (pos_ >= text_.size()) {
      fail(std::string("unexpected end of file, expected '") + c + "'");
    }
    fail(std::string("expected '") + c + "', found '" + text_[pos_] + "'");
  }
}

std::string FoamStream::read_word() {
  skip_space();
  if (pos_ >= text_.size()) {
    fail("unexpected end of file, expected a word");
  }
  if (text_[pos_] == '"') {
    const auto end = text_.find('"', pos_ + 1);
    if (end == std::string::npos) {
      fail("unterminated string");
    }
    std::string w = text_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    return w;
  }
  const std::size_t begin = pos_;
  while (pos_ < text_.size() && !is_delim(text_[pos_])) {
    ++pos_;
  }
  if (pos_ == begin) {
    fail(std::string("expected a word, found '") + text_[pos_] + "'");
  }
  return text_.substr(begin, pos_ - begin);
}

void FoamStream::skip_block() {
  skip_space();
  if (pos_ >= text_.size()) {
    fail("unexpected end of file");
  }
  int depth = 0;
  do {
    skip_space();
    if (pos_ >= text_.size()) {
      fail("unexpected end of file inside a block");
    }
    const char c = text_[pos_];
    if (c == '{' || c == '(') {
      ++depth;
      ++pos_;
    } else if (c == '}' || c == ')') {
      --depth;
      ++pos_;
    } else if (c == '"' || !is_delim(c)) {
      (void)read_word();
    } else {
      ++pos_;
    }
  } while (depth > 0);
}

void FoamStream::skip_value() {
  while (true) {
    skip_space();
    if (pos_ >= text_.size()) {
      fail("unexpected end of file, expected ';'");
    }
    const char c = text_[pos_];
    if (c == ';') {
      ++pos_;
      return;
    }
    if (c == '{' || c == '(') {
      skip_block();
    } else if (c == '}' || c == ')') {
      fail(std::string("unexpected '") + c + "', expected ';'");
    } else {
      (void)read_word();
    }
  }
}

void FoamStream::parse_header() {
  if (read_word() != "FoamFile") {
    fail("missing FoamFile header");
  }
  expect('{');
  while (!accept('}')) {
    const std::string key = read_word();
    if (key == "format" || key == "class" || key == "arch") {
      const std::string value = read_word();
      expect(';');
      if (key == "format") {
        if (value != "ascii" && value != "binary") {
          fail("unknown format '" + value + "' (ascii or binary)");
        }
        binary_ = value == "binary";
      } else if (key == "class") {
        class_ = value;
      } else {
        if (value.find("MSB") != std::string::npos) {
          fail("big-endian binary files are not supported");
        }
        label_bytes_ = value.find("label=64") != std::string::npos ? 8 : 4;
        scalar_bytes_ = value.find("scalar=32") != std::string::npos ? 4 : 8;
      }
    } else {
      skip_value();
    }
  }
}

std::int64_t FoamStream::read_integer() {
  skip_space();
  std::int64_t v = 0;
  const char *b = text_.data() + pos_;
  const char *e = text_.data() + text_.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr == b) {
    fail("expected an integer");
  }
  pos_ += static_cast<std::size_t>(ptr - b);
  return v;
}

double FoamStream::read_scalar() {
  skip_space();
  double v = 0;
  const char *b = text_.data() + pos_;
  const char *e = text_.data() + text_.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr == b) {
    fail("expected a number");
  }
  pos_ += static_cast<std::size_t>(ptr - b);
  return v;
}

void FoamStream::read_raw(void *out, std::size_t bytes) {
  if (bytes > text_.size() - pos_) {
    fail("binary data truncated (" + std::to_string(bytes) + " bytes expected, " +
         std::to_string(text_.size() - pos_) + " left)");
  }
  std::memcpy(out, text_.data() + pos_, bytes);
  pos_ += bytes;
}

std::int64_t FoamStream::read_raw_label() {
  if (label_bytes_ == 8) {
    std::int64_t v = 0;
    read_raw(&v, 8);
    return v;
  }
  std::int32_t v = 0;
  read_raw(&v, 4);
  return v;
}

double FoamStream::read_raw_scalar() {
  if (scalar_bytes_ == 4) {
    float v = 0;
    read_raw(&v, 4);
    return v;
  }
  double v = 0;
  read_raw(&v, 8);
  return v;
}

std::size_t FoamStream::read_count(bool &uniform) {
  const std::int64_t n = read_integer();
  if (n < 0) {
    fail("negative list size " + std::to_string(n));
  }
  uniform = accept('{');
  if (uniform) {
    if (static_cast<std::size_t>(n) > kMaxUniform) {
      fail("list size " + std::to_string(n) + " too large");
    }
  } else {
    expect('(');
    if (static_cast<std::size_t>(n) > text_.size() - pos_) {
      fail("list size " + std::to_string(n) + " exceeds the file size");
    }
  }
  return static_cast<std::size_t>(n);
}

namespace {
Index to_index(std::int64_t v, const FoamStream &s) {
  if (v < std::numeric_limits<Index>::min() || v > std::numeric_limits<Index>::max()) {
    s.fail("label " + std::to_string(v) + " does not fit 32 bits");
  }
  return static_cast<Index>(v);
}
} // namespace

std::vector<Index> FoamStream::read_label_list() {
  skip_space();
  std::vector<Index> out;
  if (pos_ < text_.size() && text_[pos_] == '(') { // ASCII list without a count
    ++pos_;
    while (!accept(')')) {
      out.push_back(to_index(read_integer(), *this));
    }
    return out;
  }
  bool uniform = false;
  const std::size_t n = read_count(uniform);
  if (uniform) {
    const Index v = to_index(read_integer(), *this);
    expect('}');
    return std::vector<Index>(n, v);
  }
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(to_index(binary_ ? read_raw_label() : read_integer(), *this));
  }
  expect(')');
  return out;
}

std::vector<Vec3> FoamStream::read_vector_list() {
  bool uniform = false;
  const std::size_t n = read_count(uniform);
  auto ascii_vector = [this] {
    expect('(');
    Vec3 v;
    v.x() = read_scalar();
    v.y() = read_scalar();
    v.z() = read_scalar();
    expect(')');
    return v;
  };
  if (uniform) {
    const Vec3 v = ascii_vector();
    expect('}');
    return std::vector<Vec3>(n, v);
  }
  std::vector<Vec3> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (binary_) {
      Vec3 v;
      v.x() = read_raw_scalar();
      v.y() = read_raw_scalar();
      v.z() = read_raw_scalar();
      out.push_back(v);
    } else {
      out.push_back(ascii_vector());
    }
  }
  expect(')');
  return out;
}

std::vector<std::uint8_t> FoamStream::read_bool_list() {
  bool uniform = false;
  const std::size_t n = read_count(uniform);
  auto one = [this] {
    const std::string w = read_word();
    if (w == "1" || w == "true" || w == "on" || w == "yes") {
      return std::uint8_t{1};
    }
    if (w == "0" || w == "false" || w == "off" || w == "no") {
      return std::uint8_t{0};
    }
    fail("expected a bool, found '" + w + "'");
  };
  if (uniform) {
    const auto v = one();
    expect('}');
    return std::vector<std::uint8_t>(n, v);
  }
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(one());
  }
  expect(')');
  return out;
}

void FoamStream::read_faces(std::vector<Index> &offsets, std::vector<Index> &points) {
  if (class_ == "faceCompactList") {
    offsets = read_label_list();
    points = read_label_list();
    if (offsets.empty() || offsets.front() != 0 ||
        offsets.back() != static_cast<Index>(points.size())) {
      fail("faceCompactList offsets do not match the point list");
    }
    for (std::size_t i = 1; i < offsets.size(); ++i) {
      if (offsets[i] < offsets[i - 1]) {
        fail("faceCompactList offsets decrease at face " + std::to_string(i - 1));
      }
    }
    return;
  }
  if (binary_) {
    fail("binary faceList is not supported (expected class faceCompactList)");
  }
  bool uniform = false;
  const std::size_t n = read_count(uniform);
  if (uniform) {
    fail("uniform face list is not supported");
  }
  offsets.assign(1, 0);
  points.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const auto face = read_label_list();
    points.insert(points.end(), face.begin(), face.end());
    offsets.push_back(static_cast<Index>(points.size()));
  }
  expect(')');
}

} // namespace vtank::mesh
