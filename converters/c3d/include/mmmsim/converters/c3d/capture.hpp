#pragma once
// A decoded C3D capture: marker (point) trajectories in millimetres with their residual words,
// the frame range and rate, and the whole parameter section. Analog samples are not kept.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mmmsim/converters/c3d/encoding.hpp"
#include "mmmsim/converters/c3d/parameters.hpp"

namespace mmmsim::c3d {

/// One point in one frame.
struct PointSample {
  /// Position in the capture system's lab frame, in mm (converted from POINT:UNITS).
  /// Unspecified (usually 0) when the point was not seen.
  Eigen::Vector3f p_lab_mm = Eigen::Vector3f::Zero();
  /// Word 4 of the point record as a signed 16-bit integer (float files: the float value
  /// truncated, any negative value becomes -1): bits 8..14 = camera mask, bits 0..7 = residual
  /// in units of |POINT:SCALE|. Negative = the point was not seen in this frame.
  std::int16_t residual_word = -1;

  bool seen() const { return residual_word >= 0; }
  int cameraMask() const { return seen() ? (residual_word >> 8) & 0x7f : 0; }
};

/// A C3D file's point data. Frames are addressed by 0-based index (`frame_index`) or by the
/// file's own numbering (`frame_number`, first_frame..last_frame, which need not start at 1).
struct Capture {
  std::string source;  ///< the file (or name) it was read from, for messages
  Processor processor = Processor::Intel;
  Storage storage = Storage::Float;
  /// POINT:SCALE as stored, in POINT:UNITS (negative for float storage).
  float point_scale = -1.0f;
  /// POINT:UNITS as stored ("mm" when absent) and its size in mm.
  std::string units = "mm";
  double mm_per_unit = 1.0;
  double rate_hz = 0.0;  ///< point frame rate
  long first_frame = 1;  ///< C3D number of the first frame (header word 4, or TRIAL fields)
  long last_frame = 0;   ///< C3D number of the last frame, inclusive
  int max_interpolation_gap = 0;  ///< header word 6
  /// One label per point (POINT:USED of them), from POINT:LABELS, LABELS2, … with subject
  /// prefixes ("Name:LABEL") as stored. Points without a stored label are named "POINT<n>".
  std::vector<std::string> labels;
  /// Frame-major: samples[frame_index * pointCount() + point].
  std::vector<PointSample> samples;
  int analog_channels = 0;            ///< analog channels stored per sample (skipped)
  int analog_samples_per_frame = 0;   ///< analog samples per point frame (header word 10)
  ParameterSet parameters;
  /// What the reader tolerated and the user should hear (e.g. a header frame range that
  /// disagrees with POINT:FRAMES); the CLI prints them as "mmmsim: warning: …".
  std::vector<std::string> warnings;

  int pointCount() const { return static_cast<int>(labels.size()); }
  long frameCount() const { return last_frame - first_frame + 1; }
  const PointSample& sample(long frame_index, int point) const {
    return samples[static_cast<std::size_t>(frame_index) * labels.size() + static_cast<std::size_t>(point)];
  }
  PointSample& sample(long frame_index, int point) {
    return samples[static_cast<std::size_t>(frame_index) * labels.size() + static_cast<std::size_t>(point)];
  }
  /// frame_number - first_frame, or nullopt when outside first_frame..last_frame.
  std::optional<long> frameIndex(long frame_number) const;
  /// Index of the point with exactly this label (prefix included), or -1.
  int pointIndex(std::string_view label) const;
  /// Position in mm, or nullopt when not seen.
  std::optional<Eigen::Vector3d> positionMm(long frame_index, int point) const;
  /// Residual in mm ((word & 0xff) * |POINT:SCALE| in mm), or -1 when not seen.
  double residualMm(const PointSample& sample) const;
  /// Number of (frame, point) samples that were not seen.
  std::size_t unseenCount() const;
};

}  // namespace mmmsim::c3d
