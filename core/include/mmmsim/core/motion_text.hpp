#pragma once
// The seed's MMM text format (SPEC §3.1), for any joint layout: per frame `dof` numbers, then the
// timestamp in milliseconds, all whitespace-separated. Line structure carries no meaning.
#include <filesystem>
#include <string>
#include <string_view>

#include "mmmsim/core/motion.hpp"

namespace mmmsim {

/// Parses text; `source_name` is used in error messages. Throws InputError ("file:line:col: …")
/// on a non-numeric token, NaN/Inf, an incomplete last frame, non-increasing timestamps or an
/// empty input.
Motion parseMotionText(std::string_view text, const LayoutPtr& layout, const std::string& source_name);
Motion readMotionText(const std::filesystem::path& path, const LayoutPtr& layout);

/// Shortest text that reads back to exactly the same double.
std::string formatNumber(double value);
std::string formatMotionText(const Motion& motion);
/// Writes atomically (temporary file + rename). Throws InputError if a value is not finite.
void writeMotionText(const std::filesystem::path& path, const Motion& motion);

}  // namespace mmmsim
