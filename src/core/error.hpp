#pragma once
/// Errors that reach the user. InputError: bad input (exit code 2), names file, line and key.
/// RunError: the run itself failed (exit code 1).
#include <optional>
#include <stdexcept>
#include <string>

namespace vtank {

/// Where in an input something was found: file, 1-based line (0 = unknown) and key path.
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string key_path;

  /// "file:line: a.b" with the parts that are known.
  [[nodiscard]] std::string describe() const;
};

/// Bad user input. what() is the full message including the location.
class InputError : public std::runtime_error {
public:
  InputError(SourceLocation where, const std::string &message);
  explicit InputError(const std::string &message);
  [[nodiscard]] const SourceLocation &where() const { return where_; }
  [[nodiscard]] const std::string &message() const { return message_; }

private:
  SourceLocation where_;
  std::string message_;
};

/// A failure while running a valid case (divergence, no equilibrium found, I/O failure...).
class RunError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Process exit codes of the `vtank` command.
enum class ExitCode : int { ok = 0, run_failure = 1, bad_input = 2 };

} // namespace vtank
