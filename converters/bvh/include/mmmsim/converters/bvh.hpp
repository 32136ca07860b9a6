#pragma once
// BVH (Biovision hierarchical motion): the skeleton (HIERARCHY) and the channel values (MOTION)
// exactly as in the file — rotations in degrees, positions in the file's length unit.
//
// Reader: ROOT/JOINT/End Site blocks, OFFSET, CHANNELS with any order per joint (ZXY, ZYX, …, and
// position channels on any joint), several ROOTs, LF/CRLF/CR/mixed line ends, joint names with
// colons or spaces (the name is the rest of the line), numbers like ".0083333". One motion line
// per frame with exactly the declared channel count. Errors → InputError "file:line:col: …".
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/core/rotation.hpp"

namespace mmmsim::converters {

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

/// "Xrotation" etc.
const char* bvhChannelName(BvhChannel c);
inline bool isRotation(BvhChannel c) { return c >= BvhChannel::Xrotation; }
/// The axis a channel moves along or turns about.
inline Axis channelAxis(BvhChannel c) { return static_cast<Axis>(static_cast<int>(c) % 3); }

struct BvhJoint {
  std::string name;
  int parent = -1;                                   ///< index in BvhSkeleton::joints; −1 = a ROOT
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< in the parent's frame, file units
  std::vector<BvhChannel> channels;                  ///< in file order; rotations compose in this order
  int first_channel = 0;                             ///< column of channels[0] in a motion line
  /// End Site offsets of this joint (file units, this joint's frame); usually zero or one.
  std::vector<Eigen::Vector3d> end_sites;
  int line = 0;  ///< line of the ROOT/JOINT keyword (for messages)
};

/// Joints in file order (depth-first; every parent before its children).
struct BvhSkeleton {
  std::vector<BvhJoint> joints;
  int channel_count = 0;

  int jointCount() const { return static_cast<int>(joints.size()); }
  int endSiteCount() const;
  /// Index of the joint with this name, or −1.
  int find(std::string_view name) const;
  /// Like find; throws InputError naming `source` when there is no such joint.
  int at(std::string_view name, const std::string& source) const;
};

struct BvhMotion {
  BvhSkeleton skeleton;
  double frame_time_s = 0;  ///< "Frame Time:" in seconds
  FrameMatrix values;       ///< frames × channel_count: degrees for rotations, file units for positions

  int frameCount() const { return static_cast<int>(values.rows()); }
};

/// Parses BVH text. Throws InputError("source:line:col: …") on an unknown keyword, a missing or
/// extra brace, a CHANNELS count that does not match the names, an unknown channel name, a
/// duplicate joint name, a non-numeric/NaN/Inf value, a motion line with the wrong number of
/// values, fewer or more motion lines than "Frames:", a non-positive frame time, an empty file.
BvhMotion parseBvh(std::string_view text, const std::string& source);
BvhMotion readBvh(const std::filesystem::path& path);

/// Length units of a BVH file (the format does not say).
enum class BvhUnit {
  Auto,        ///< choose from the rest-pose height (bvhGuessUnit)
  Millimetre,
  Centimetre,
  Metre,
  Inch,
  CmuAsf,      ///< the CMU database's ASF length unit: one unit = 1/0.45 inch (ASF "length 0.45")
  Unknown,     ///< not a length unit we know: the skeleton is only scaled to a body height
};
/// "auto", "mm", "cm", "m", "inch", "cmu", "unknown"; throws UsageError for other names.
BvhUnit parseBvhUnit(std::string_view name);
const char* bvhUnitName(BvhUnit unit);
/// Millimetres per file unit; 0 for Auto and Unknown.
double bvhUnitToMm(BvhUnit unit);

}  // namespace mmmsim::converters
