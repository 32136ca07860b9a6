#pragma once
// Errors that the CLI turns into exit code 2 (usage or input error).
// Every message names the file and, where there is one, the line and column.
#include <stdexcept>
#include <string>

namespace mmmsim {

/// Bad input data: a malformed, truncated or inconsistent file, a NaN, an unknown name.
/// what() is "file:line:col: message" (line/col omitted when 0).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, int column, const std::string& message);
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Bad arguments: unknown option values, inconsistent flags, output that would overwrite input.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line:col: message", leaving out line and column when they are 0.
std::string formatLocation(const std::string& file, int line, int column, const std::string& message);

}  // namespace mmmsim
