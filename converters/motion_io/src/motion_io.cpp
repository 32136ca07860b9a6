#include "mmmsim/converters/motion_io.hpp"

#include <cctype>
#include <iostream>

#include "mmmsim/converters/layout_names.hpp"
#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/converters/bvh_mapping.hpp"
#include "mmmsim/converters/bvh_to_mmm.hpp"
#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/converters/mmm_to_bvh.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::converters {
namespace fs = std::filesystem;

MotionFormat motionFormatByName(const std::string& name) {
  if (name == "auto") return MotionFormat::Auto;
  if (name == "text" || name == "mmm") return MotionFormat::Text;
  if (name == "kit" || name == "xml") return MotionFormat::Kit;
  if (name == "bvh") return MotionFormat::Bvh;
  throw UsageError("unknown motion format '" + name + "' (known: auto, text, kit, bvh)");
}

const char* motionFormatName(MotionFormat format) {
  switch (format) {
    case MotionFormat::Auto: return "auto";
    case MotionFormat::Text: return "text";
    case MotionFormat::Kit: return "kit";
    case MotionFormat::Bvh: return "bvh";
  }
  return "?";
}

MotionFormat resolveMotionFormat(MotionFormat format, const fs::path& path) {
  if (format != MotionFormat::Auto) return format;
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".xml") return MotionFormat::Kit;
  if (ext == ".bvh") return MotionFormat::Bvh;
  return MotionFormat::Text;
}

namespace {
void requireMmm(const FormatOptions& options, MotionFormat format) {
  if (options.layout != "mmm")
    throw UsageError(std::string("the ") + motionFormatName(format) + " format holds MMM motions only (got --layout " + options.layout + ")");
}
}  // namespace

MotionRead readMotionAnyDetailed(const fs::path& path, MotionFormat format, const FormatOptions& options) {
  MotionRead r;
  r.format = resolveMotionFormat(format, path);
  switch (r.format) {
    case MotionFormat::Kit: {
      requireMmm(options, r.format);
      KitImport in = readKitAsMmm(path, options.kit_motion);
      r.motion = std::move(in.motion);
      r.height_m = in.height_m;
      r.mass_kg = in.mass_kg;
      r.warnings = std::move(in.warnings);
      break;
    }
    case MotionFormat::Bvh: {
      requireMmm(options, r.format);
      const BvhMotion bvh = readBvh(path);
      const BvhSkeletonMapping mapping = options.bvh_mapping.empty() ? detectBvhMapping(bvh.skeleton, path.string())
                                                                     : bvhMappingByNameOrPath(options.bvh_mapping);
      BvhToMmmOptions o;
      o.height_m = options.height_m;
      if (!options.bvh_unit.empty()) o.unit = parseBvhUnit(options.bvh_unit);
      BvhToMmmResult out = bvhToMmm(bvh, mapping, o, path.string());
      r.motion = std::move(out.motion);
      r.height_m = out.height_m;
      r.bvh_mapping = mapping.name;
      r.bvh_mapping_detected = options.bvh_mapping.empty();
      r.warnings = std::move(out.warnings);
      r.warnings.insert(r.warnings.begin(), "BVH skeleton mapping '" + mapping.name + "', unit " + bvhUnitName(out.unit) + ", " +
                                                formatNumber(out.mm_per_unit) + " mm per file unit, MMM height " +
                                                formatNumber(out.height_m) + " m");
      break;
    }
    default:
      r.motion = readMotionText(path, layoutByName(options.layout));
  }
  return r;
}

std::vector<std::string> writeMotionAnyDetailed(const fs::path& path, const Motion& motion, MotionFormat format, const FormatOptions& options) {
  switch (resolveMotionFormat(format, path)) {
    case MotionFormat::Kit: {
      KitExportOptions o;
      o.name = options.kit_name;
      o.height_m = options.height_m.value_or(kDefaultBodyHeight_m);
      o.mass_kg = options.mass_kg.value_or(70.0);
      writeMmmAsKit(path, motion, o);
      return {};
    }
    case MotionFormat::Bvh: {
      MmmToBvhOptions o;
      o.height_m = options.height_m.value_or(kDefaultBodyHeight_m);
      o.unit = options.bvh_unit.empty() || options.bvh_unit == "auto" ? BvhUnit::Centimetre : parseBvhUnit(options.bvh_unit);
      return writeMmmAsBvh(path, motion, o);
    }
    default:
      writeMotionText(path, motion);
      return {};
  }
}

Motion readMotionAny(const fs::path& path, MotionFormat format, const FormatOptions& options) {
  MotionRead r = readMotionAnyDetailed(path, format, options);
  for (const std::string& w : r.warnings) std::cerr << "mmmsim: warning: " << w << "\n";
  return std::move(r.motion);
}

void writeMotionAny(const fs::path& path, const Motion& motion, MotionFormat format, const FormatOptions& options) {
  for (const std::string& w : writeMotionAnyDetailed(path, motion, format, options)) std::cerr << "mmmsim: warning: " << w << "\n";
}

}  // namespace mmmsim::converters
