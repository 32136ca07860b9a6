#pragma once
// Reading and writing motions in any supported file format (the seed's text format in any layout,
// KIT MMM XML (legacy) and BVH, both MMM only) — for the CLI's subcommands, batch and Python.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::converters {

enum class MotionFormat { Auto, Text, Kit, Bvh };

/// "auto", "text", "kit", "bvh"; throws UsageError for anything else.
MotionFormat motionFormatByName(const std::string& name);
const char* motionFormatName(MotionFormat format);
/// Auto resolved by the file name: *.xml → Kit, *.bvh → Bvh, anything else → Text.
MotionFormat resolveMotionFormat(MotionFormat format, const std::filesystem::path& path);

struct FormatOptions {
  std::string layout = "mmm";      ///< text format: joint layout (mmm, hmc, …); kit and bvh are mmm only
  std::string bvh_mapping;         ///< BVH → MMM: built-in mapping name or JSON path; empty = detect
  std::string bvh_unit;            ///< BVH: "auto"/"cm"/…; reading default from the mapping, writing default "cm"
  std::optional<double> height_m;  ///< BVH → MMM: MMM height; writing KIT/BVH: model height (default 1.75 m)
  std::optional<double> mass_kg;   ///< writing KIT: body mass (default 70 kg)
  std::string kit_motion;          ///< reading KIT: <Motion name> (default the first)
  std::string kit_name = "mmmsim"; ///< writing KIT: <Motion name>
};

struct MotionRead {
  Motion motion;
  MotionFormat format = MotionFormat::Text;
  std::optional<double> height_m, mass_kg;  ///< from the file (KIT) or the conversion (BVH)
  std::vector<std::string> warnings;        ///< things the user should be told (dropped joints, units, …)
  std::string bvh_mapping;                  ///< BVH: the skeleton mapping used (given or detected)
  bool bvh_mapping_detected = false;        ///< BVH: chosen from the joint names
};

/// Reads a motion; throws InputError for bad files, UsageError for bad options.
MotionRead readMotionAnyDetailed(const std::filesystem::path& path, MotionFormat format, const FormatOptions& options = {});
/// Writes atomically; returns the warnings (e.g. irregular timestamps for BVH).
std::vector<std::string> writeMotionAnyDetailed(const std::filesystem::path& path, const Motion& motion, MotionFormat format,
                                                const FormatOptions& options = {});

/// Short forms: warnings go to stderr as "mmmsim: warning: …".
Motion readMotionAny(const std::filesystem::path& path, MotionFormat format, const FormatOptions& options = {});
void writeMotionAny(const std::filesystem::path& path, const Motion& motion, MotionFormat format, const FormatOptions& options = {});

}  // namespace mmmsim::converters
