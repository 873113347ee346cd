#include "vtank/core/error.hpp"

#include <string_view>

namespace vtank {

std::string SourceLocation::describe() const {
  std::string text;
  text.append(file.empty() ? std::string_view("<input>") : std::string_view(file));
  if (line > 0) {
    text.append(1, ':').append(std::to_string(line));
  }
  if (!key_path.empty()) {
    text.append(": ").append(key_path);
  }
  return text;
}

InputError::InputError(SourceLocation where, const std::string &message)
    : std::runtime_error(where.describe() + ": " + message), where_(std::move(where)),
      message_(message) {}

InputError::InputError(const std::string &message)
    : std::runtime_error(message), message_(message) {}

} // namespace vtank
