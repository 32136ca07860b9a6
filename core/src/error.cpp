#include "mmmsim/core/error.hpp"

namespace mmmsim {

std::string formatLocation(const std::string& file, int line, int column, const std::string& message) {
  // Appends one piece at a time (GCC 12 warns falsely on "…" + std::to_string(…)).
  std::string out = file;
  if (line > 0) {
    out.append(":").append(std::to_string(line));
    if (column > 0) out.append(":").append(std::to_string(column));
  }
  out.append(": ").append(message);
  return out;
}

InputError::InputError(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(formatLocation(file, line, column, message)) {}

}  // namespace mmmsim
