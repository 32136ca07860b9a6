// C3D writer: header, parameter section (via parameter_section.cpp), data section, in any
// processor type and storage.
#include <algorithm>
#include <cmath>

#include "byte_codec.hpp"
#include "mmmsim/converters/c3d/writer.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "parameter_section.hpp"

namespace mmmsim::c3d {
namespace {
using detail::kBlockBytes;

[[noreturn]] void fail(const std::string& message) { throw UsageError("C3D writer: " + message); }

/// Largest |coordinate| in mm over the seen samples; throws on a non-finite one.
double maxAbsCoordinate(const Capture& c) {
  double m = 0.0;
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const PointSample& s = c.samples[i];
    if (!s.seen()) continue;
    if (!s.p_lab_mm.allFinite())
      fail("point '" + c.labels[i % c.labels.size()] + "' in frame " + std::to_string(c.first_frame + static_cast<long>(i / c.labels.size())) +
           " is seen but has a non-finite coordinate");
    m = std::max(m, static_cast<double>(s.p_lab_mm.cwiseAbs().maxCoeff()));
  }
  return m;
}

/// The capture's own |POINT:SCALE| in mm, or 0 when it has none.
double ownScaleMm(const Capture& c) {
  const double own = std::fabs(static_cast<double>(c.point_scale)) * c.mm_per_unit;
  return std::isfinite(own) && own > 0 ? own : 0.0;
}

double chooseScaleMm(const Capture& c, const WriteOptions& o, double max_abs) {
  if (o.scale_mm > 0) {
    if (!std::isfinite(o.scale_mm)) fail("the scale must be finite");
    if (o.storage == Storage::Integer && max_abs / o.scale_mm >= 32767.0)
      fail("a coordinate of " + std::to_string(max_abs) + " mm does not fit 16 bits at a scale of " + std::to_string(o.scale_mm) + " mm");
    return o.scale_mm;
  }
  // Float storage uses the scale only for residuals: keep it. Integer storage must fit 16 bits.
  const double own = ownScaleMm(c);
  if (own > 0 && (o.storage == Storage::Float || max_abs / own < 32767.0)) return own;
  return max_abs > 0 ? max_abs / 32000.0 : 0.1;
}

/// The residual word for a new scale: camera mask kept, residual byte rescaled so the residual
/// in mm stays as close as 8 bits allow (a measured point keeps a non-zero residual).
std::int16_t rescaledResidualWord(std::int16_t word, double factor) {
  if (word < 0) return -1;
  if (factor == 1.0) return word;
  const int residual = word & 0xff;
  int scaled = static_cast<int>(std::lround(residual * factor));
  scaled = std::clamp(scaled, residual > 0 ? 1 : 0, 255);
  return static_cast<std::int16_t>((word & 0x7f00) | scaled);
}

bool isContinuation(const std::string& name, const std::string& base) {
  if (name.size() < base.size() || !equalsIgnoreCase(std::string_view(name).substr(0, base.size()), base)) return false;
  return std::all_of(name.begin() + static_cast<long>(base.size()), name.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
}

/// Keeps the stored POINT:LABELS… when they already start with `labels`, else rewrites them in
/// chunks of at most 255 (POINT:LABELS, LABELS2, …).
void setLabels(ParameterSet& params, const std::vector<std::string>& labels) {
  const std::vector<std::string> stored = continuedStrings(params, "POINT", "LABELS");
  if (stored.size() >= labels.size() && std::equal(labels.begin(), labels.end(), stored.begin())) return;
  params.eraseIf([](const Parameter& p) { return equalsIgnoreCase(p.group, "POINT") && isContinuation(p.name, "LABELS"); });
  std::size_t width = 1;
  for (const auto& l : labels) {
    if (l.size() > 255) fail("the label '" + l.substr(0, 40) + "…' is longer than 255 characters");
    width = std::max(width, l.size());
  }
  const std::size_t per_chunk = std::max<std::size_t>(1, std::min<std::size_t>(255, 32000 / width));
  std::size_t k = 1;
  for (std::size_t start = 0; start < labels.size() || k == 1; start += per_chunk, ++k) {
    const auto end = std::min(labels.size(), start + per_chunk);
    std::vector<std::string> chunk(labels.begin() + static_cast<long>(start), labels.begin() + static_cast<long>(end));
    Parameter p = Parameter::ofStrings("POINT", k == 1 ? "LABELS" : "LABELS" + std::to_string(k), chunk);
    p.dims[0] = static_cast<int>(width);
    p.chars.clear();
    for (const auto& l : chunk) p.chars += l + std::string(width - l.size(), ' ');
    params.set(std::move(p));
  }
}

void put16(std::string& out, std::size_t at, int value, Processor processor) {
  detail::encodeInt16(static_cast<std::int16_t>(value > 32767 ? value - 65536 : value), processor, reinterpret_cast<std::uint8_t*>(&out[at]));
}
void putFloat(std::string& out, std::size_t at, float value, Processor processor) {
  detail::encodeFloat(value, processor, reinterpret_cast<std::uint8_t*>(&out[at]));
}

std::vector<int> splitFrameNumber(long n) { return {static_cast<int>(n & 0xffff), static_cast<int>((n >> 16) & 0xffff)}; }

}  // namespace

std::string encodeC3d(const Capture& c, const WriteOptions& o) {
  const long frames = c.frameCount();
  const std::size_t points = c.labels.size();
  if (frames < 0 || c.first_frame < 0) fail("the frame range " + std::to_string(c.first_frame) + ".." + std::to_string(c.last_frame) + " is invalid");
  if (c.last_frame > 0x7fffffffL) fail("frame numbers above 2^31 cannot be stored");
  if (c.samples.size() != static_cast<std::size_t>(frames) * points)
    fail("the capture has " + std::to_string(c.samples.size()) + " samples for " + std::to_string(frames) + " frames x " + std::to_string(points) + " points");
  if (points > 65535) fail("more than 65535 points");
  if (frames > 0 && !(std::isfinite(c.rate_hz) && c.rate_hz > 0)) fail("the frame rate must be positive");
  if (o.analog_channels < 0 || (o.analog_channels > 0 && o.analog_samples_per_frame < 1)) fail("invalid analog channel layout");
  const long analog_values = static_cast<long>(o.analog_channels) * (o.analog_channels > 0 ? o.analog_samples_per_frame : 0);
  if (analog_values > 65535) fail("more than 65535 analog values per frame");

  const double max_abs = maxAbsCoordinate(c);
  // Quantise with exactly the scale the file will store, so decoding inverts encoding.
  const double scale_mm = static_cast<float>(chooseScaleMm(c, o, max_abs));
  const float stored_scale = static_cast<float>(o.storage == Storage::Float ? -scale_mm : scale_mm);
  const double residual_factor = ownScaleMm(c) > 0 ? ownScaleMm(c) / scale_mm : 1.0;

  ParameterSet params = c.parameters;
  params.set(Parameter::ofInt16("POINT", "USED", {static_cast<int>(points)}));
  params.set(Parameter::ofFloat("POINT", "SCALE", {stored_scale}));
  params.set(Parameter::ofFloat("POINT", "RATE", {static_cast<float>(c.rate_hz)}));
  params.set(frames <= 65535 ? Parameter::ofInt16("POINT", "FRAMES", {static_cast<int>(frames)})
                             : Parameter::ofFloat("POINT", "FRAMES", {static_cast<double>(frames)}));
  params.set(Parameter::ofString("POINT", "UNITS", "mm"));
  params.set(Parameter::ofInt16("POINT", "DATA_START", {0}));  // patched below
  setLabels(params, c.labels);
  if (o.analog_channels > 0) {
    const auto n = static_cast<std::size_t>(o.analog_channels);
    params.set(Parameter::ofInt16("ANALOG", "USED", {o.analog_channels}));
    params.set(Parameter::ofFloat("ANALOG", "RATE", {c.rate_hz * o.analog_samples_per_frame}));
    params.set(Parameter::ofFloat("ANALOG", "GEN_SCALE", {1.0}));
    params.set(Parameter::ofFloat("ANALOG", "SCALE", std::vector<double>(n, 1.0), false));
    params.set(Parameter::ofInt16("ANALOG", "OFFSET", std::vector<int>(n, 0), false));
    if (continuedStrings(params, "ANALOG", "LABELS").size() < n) {
      std::vector<std::string> names;
      for (std::size_t i = 0; i < n; ++i) names.push_back(std::string("A").append(std::to_string(i + 1)));
      params.set(Parameter::ofStrings("ANALOG", "LABELS", names));
    }
  } else if (params.findGroup("ANALOG")) {
    params.set(Parameter::ofInt16("ANALOG", "USED", {0}));  // ANALOG:RATE may stay: no analog data is written
  }
  if (params.find("TRIAL", "ACTUAL_START_FIELD") || params.find("TRIAL", "ACTUAL_END_FIELD") || c.last_frame > 65535) {
    params.set(Parameter::ofInt16("TRIAL", "ACTUAL_START_FIELD", splitFrameNumber(c.first_frame), false));
    params.set(Parameter::ofInt16("TRIAL", "ACTUAL_END_FIELD", splitFrameNumber(c.last_frame), false));
  }

  std::string section = detail::encodeParameterSection(params, o.processor);
  const std::size_t parameter_blocks = section.size() / kBlockBytes;
  const int data_block = static_cast<int>(2 + parameter_blocks);
  params.set(Parameter::ofInt16("POINT", "DATA_START", {data_block}));
  section = detail::encodeParameterSection(params, o.processor);  // same size: only a value changed

  const std::size_t word = o.storage == Storage::Float ? 4 : 2;
  const std::size_t frame_bytes = (points * 4 + static_cast<std::size_t>(analog_values)) * word;
  const std::size_t data_bytes = frame_bytes * static_cast<std::size_t>(frames);
  const std::size_t data_offset = kBlockBytes + section.size();
  std::string out((data_offset + data_bytes + kBlockBytes - 1) / kBlockBytes * kBlockBytes, '\0');

  // Header (block 1); word n is at byte 2(n-1).
  out[0] = 2;
  out[1] = 0x50;
  put16(out, 2, static_cast<int>(points), o.processor);
  put16(out, 4, static_cast<int>(analog_values), o.processor);
  put16(out, 6, static_cast<int>(std::min<long>(c.first_frame, 65535)), o.processor);
  put16(out, 8, static_cast<int>(std::min<long>(c.last_frame, 65535)), o.processor);
  put16(out, 10, std::clamp(c.max_interpolation_gap, 0, 65535), o.processor);
  putFloat(out, 12, stored_scale, o.processor);
  put16(out, 16, data_block, o.processor);
  put16(out, 18, o.analog_channels > 0 ? o.analog_samples_per_frame : 0, o.processor);
  putFloat(out, 20, static_cast<float>(c.rate_hz), o.processor);
  put16(out, 2 * 149, 12345, o.processor);  // word 150: event labels have 4 characters (no events)
  std::copy(section.begin(), section.end(), out.begin() + static_cast<long>(kBlockBytes));

  // Data: per frame the points (x, y, z, residual word), then zero analog values.
  for (long f = 0; f < frames; ++f) {
    std::size_t at = data_offset + static_cast<std::size_t>(f) * frame_bytes;
    for (std::size_t p = 0; p < points; ++p, at += 4 * word) {
      const PointSample& s = c.samples[static_cast<std::size_t>(f) * points + p];
      const std::int16_t residual_word = rescaledResidualWord(s.residual_word, residual_factor);
      if (o.storage == Storage::Integer) {
        for (int k = 0; k < 3; ++k) {
          const long q = s.seen() ? std::lround(s.p_lab_mm[k] / scale_mm) : 0;
          if (q < -32768 || q > 32767) fail("coordinate out of 16-bit range at the chosen scale");
          put16(out, at + 2 * static_cast<std::size_t>(k), static_cast<int>(q), o.processor);
        }
        detail::encodeInt16(residual_word, o.processor, reinterpret_cast<std::uint8_t*>(&out[at + 6]));
      } else {
        for (int k = 0; k < 3; ++k) putFloat(out, at + 4 * static_cast<std::size_t>(k), s.seen() ? s.p_lab_mm[k] : 0.0f, o.processor);
        putFloat(out, at + 12, static_cast<float>(residual_word), o.processor);
      }
    }
  }
  return out;
}

void writeC3d(const std::filesystem::path& path, const Capture& capture, const WriteOptions& options) {
  writeFileAtomically(path, encodeC3d(capture, options));
}

}  // namespace mmmsim::c3d
