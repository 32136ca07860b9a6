#include "mmmsim/core/error.hpp"

namespace mmmsim {

std::string formatLocation(const std::string& file, int line, int column, const std::string& message) {
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out + ": " + message;
}

InputError::InputError(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(formatLocation(file, line, column, message)) {}

}  // namespace mmmsim
