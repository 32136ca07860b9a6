// Writing KIT legacy MMM XML in KIT's own layout. Hand-formatted (tabs, single quotes) so that a
// file we write diffs cleanly against KIT's; text and attribute values are escaped.
#include <charconv>
#include <cmath>

#include "mmmsim/converters/kit_xml.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::converters {
namespace {

std::string escaped(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '\'': out += "&apos;"; break;
      case '"': out += "&quot;"; break;
      // A raw CR would come back as LF (XML end-of-line handling turns CR LF and CR into LF):
      // as a character reference it survives (found by fuzz_kitxml: a name with CR LF in it).
      case '\r': out += "&#13;"; break;
      default: out += c;
    }
  }
  return out;
}

class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}
  void number(double v, const char* what, int frame) {
    if (!std::isfinite(v))
      throw InputError("KIT XML writer: " + std::string(what) + " of frame " + std::to_string(frame) + " is not finite; refusing to write it");
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out_.append(buffer, ptr);
  }
  // "<tag>v v v</tag>"; KIT's joint vectors carry a space after every value ("v v v </tag>").
  void vectorLine(const char* indent, const char* tag, const double* v, int n, int frame, bool trailing_space) {
    out_ += indent;
    out_ += '<';
    out_ += tag;
    out_ += '>';
    for (int i = 0; i < n; ++i) {
      if (i > 0) out_ += ' ';
      number(v[i], tag, frame);
    }
    if (trailing_space) out_ += ' ';
    out_ += "</";
    out_ += tag;
    out_ += ">\n";
  }
  std::string& out_;
};

void checkSizes(const KitMotion& m) {
  const int n = m.frameCount(), j = m.jointCount();
  auto bad = [&](const char* what) { throw InputError("KIT XML writer: " + std::string(what) + " does not match " + std::to_string(n) + " frames × " + std::to_string(j) + " joints"); };
  if (m.root_position_mm.rows() != n || m.root_position_mm.cols() != 3) bad("RootPosition");
  if (m.root_rotation_rad.rows() != n || m.root_rotation_rad.cols() != 3) bad("RootRotation");
  if (m.joint_position_rad.rows() != n || m.joint_position_rad.cols() != j) bad("JointPosition");
  if (m.joint_velocity.rows() != 0 && (m.joint_velocity.rows() != n || m.joint_velocity.cols() != j)) bad("JointVelocity");
  if (m.joint_acceleration.rows() != 0 && (m.joint_acceleration.rows() != n || m.joint_acceleration.cols() != j)) bad("JointAcceleration");
  if (n == 0) throw InputError("KIT XML writer: a motion needs at least one frame");
  for (int i = 1; i < n; ++i)
    if (!(m.timesteps_s[i] > m.timesteps_s[i - 1])) throw InputError("KIT XML writer: timesteps must increase (frame " + std::to_string(i) + ")");
}

}  // namespace

std::string formatKitXml(const KitMotion& m) {
  checkSizes(m);
  std::string out;
  const int n = m.frameCount(), j = m.jointCount();
  out.reserve(static_cast<size_t>(n) * (static_cast<size_t>(j) * 3 * 12 + 400) + 4096);
  Writer w(out);
  out += "<?xml version='1.0'?>\n<MMM>\n\t<Motion name='" + escaped(m.name) + "'>\n";
  for (size_t i = 0; i < m.comments.size(); ++i) {
    if (i == 0) out += "\t\t<Comments>\n";
    out += "\t\t\t<text>" + escaped(m.comments[i]) + "</text>\n";
    if (i + 1 == m.comments.size()) out += "\t\t</Comments>\n";
  }
  if (!m.model_file.empty()) out += "\t\t<Model>\n\t\t\t<File>" + escaped(m.model_file) + "</File>\n\t\t</Model>\n";
  if (!m.processor_type.empty() || m.height_m || m.mass_kg) {
    out += "\t\t<ModelProcessorConfig type='" + escaped(m.processor_type) + "'>\n";
    if (m.height_m) {
      out += "\t\t\t<Height>";
      w.number(*m.height_m, "Height", 0);
      out += "</Height>\n";
    }
    if (m.mass_kg) {
      out += "\t\t\t<Mass>";
      w.number(*m.mass_kg, "Mass", 0);
      out += "</Mass>\n";
    }
    out += "\t\t</ModelProcessorConfig>\n";
  }
  out += "\t\t<JointOrder>\n";
  for (const std::string& name : m.joint_order) out += "\t\t\t<Joint name='" + escaped(name) + "'/>\n";
  out += "\t\t</JointOrder>\n\t\t<MotionFrames>\n";
  const char* in = "\t\t\t\t";
  for (int f = 0; f < n; ++f) {
    out += "\t\t\t<MotionFrame>\n\t\t\t\t<Timestep>";
    w.number(m.timesteps_s[f], "Timestep", f);
    out += "</Timestep>\n";
    w.vectorLine(in, "RootPosition", m.root_position_mm.row(f).data(), 3, f, false);
    w.vectorLine(in, "RootRotation", m.root_rotation_rad.row(f).data(), 3, f, false);
    w.vectorLine(in, "JointPosition", m.joint_position_rad.row(f).data(), j, f, true);
    if (m.joint_velocity.rows()) w.vectorLine(in, "JointVelocity", m.joint_velocity.row(f).data(), j, f, true);
    if (m.joint_acceleration.rows()) w.vectorLine(in, "JointAcceleration", m.joint_acceleration.row(f).data(), j, f, true);
    out += "\t\t\t</MotionFrame>\n";
  }
  out += "\t\t</MotionFrames>\n\t</Motion>\n\n</MMM>\n";
  return out;
}

void writeKitXml(const std::filesystem::path& path, const KitMotion& motion) {
  writeFileAtomically(path, formatKitXml(motion));
}

}  // namespace mmmsim::converters
