#include "vtank/core/error.hpp"

namespace vtank {

std::string SourceLocation::describe() const {
  std::string text = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    text += ":" + std::to_string(line);
  }
  if (!key_path.empty()) {
    text += ": key '" + key_path + "'";
  }
  return text;
}

InputError::InputError(SourceLocation where, const std::string &message)
    : std::runtime_error(where.describe() + ": " + message), where_(std::move(where)),
      message_(message) {}

InputError::InputError(const std::string &message)
    : std::runtime_error(message), message_(message) {}

} // namespace vtank
