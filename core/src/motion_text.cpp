#include "mmmsim/core/motion_text.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

std::string shortened(std::string_view token) {
  return token.size() > 40 ? std::string(token.substr(0, 40)) + "…" : std::string(token);
}

}  // namespace

Motion parseMotionText(std::string_view text, const LayoutPtr& layout, const std::string& source) {
  const int width = layout->dof() + 1;
  std::vector<double> values;
  values.reserve(text.size() / 8);
  int line = 1, column = 1;
  int partial_line = 0, partial_column = 0;  // where the current (maybe incomplete) frame starts
  double previous_time = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    const char c = text[pos];
    if (isSpace(c)) {
      if (c == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
      ++pos;
      continue;
    }
    size_t end = pos;
    while (end < text.size() && !isSpace(text[end])) ++end;
    const std::string_view token = text.substr(pos, end - pos);
    const std::string_view number = (token.size() > 1 && token[0] == '+') ? token.substr(1) : token;
    double value = 0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (ec == std::errc::result_out_of_range)
      throw InputError(source, line, column, "number out of range: '" + shortened(token) + "'");
    if (ec != std::errc() || ptr != number.data() + number.size())
      throw InputError(source, line, column, "expected a number, found '" + shortened(token) + "'");
    if (!std::isfinite(value))
      throw InputError(source, line, column, "non-finite value '" + shortened(token) + "' (NaN and Inf are not allowed)");
    const size_t index_in_frame = values.size() % width;
    if (index_in_frame == 0) {
      partial_line = line;
      partial_column = column;
    }
    if (index_in_frame == static_cast<size_t>(width - 1)) {
      const size_t frame = values.size() / width;
      if (frame > 0 && !(value > previous_time))
        throw InputError(source, line, column,
                         "timestamp " + formatNumber(value) + " ms of frame " + std::to_string(frame) +
                             " is not after " + formatNumber(previous_time) + " ms of frame " +
                             std::to_string(frame - 1) + " (timestamps must increase)");
      previous_time = value;
    }
    values.push_back(value);
    column += static_cast<int>(token.size());
    pos = end;
  }
  if (values.empty()) throw InputError(source, 0, 0, "empty motion file: no numbers (expected frames of " +
                                                         std::to_string(width) + " numbers for layout " + layout->name() + ")");
  const size_t left_over = values.size() % width;
  if (left_over != 0)
    throw InputError(source, partial_line, partial_column,
                     "incomplete frame: " + std::to_string(values.size() / width) + " complete frames of " +
                         std::to_string(width) + " numbers (" + std::to_string(layout->dof()) +
                         " values + timestamp, layout " + layout->name() + ") read, " + std::to_string(left_over) +
                         " numbers left over");
  const int frames = static_cast<int>(values.size() / width);
  Motion motion(layout, frames);
  for (int f = 0; f < frames; ++f) {
    const double* row = values.data() + static_cast<size_t>(f) * width;
    for (int i = 0; i < layout->dof(); ++i) motion.frames(f, i) = row[i];
    motion.timestamps_ms[f] = row[width - 1];
  }
  return motion;
}

Motion readMotionText(const std::filesystem::path& path, const LayoutPtr& layout) {
  return parseMotionText(readWholeFile(path), layout, path.string());
}

std::string formatNumber(double value) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ptr);
}

std::string formatMotionText(const Motion& motion) {
  std::string out;
  out.reserve(static_cast<size_t>(motion.frameCount()) * (motion.dof() + 1) * 12);
  char buffer[32];
  for (int f = 0; f < motion.frameCount(); ++f) {
    for (int i = 0; i <= motion.dof(); ++i) {
      const double v = i < motion.dof() ? motion.frames(f, i) : motion.timestamps_ms[f];
      if (!std::isfinite(v))
        throw InputError("frame " + std::to_string(f) + ", value " + std::to_string(i) + " is not finite; refusing to write it");
      const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
      out.append(buffer, ptr);
      out.push_back(i < motion.dof() ? ' ' : '\n');
    }
  }
  return out;
}

void writeMotionText(const std::filesystem::path& path, const Motion& motion) {
  writeFileAtomically(path, formatMotionText(motion));
}

}  // namespace mmmsim
