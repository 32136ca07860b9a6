#include "mmmsim/converters/mmm_to_bvh.hpp"

#include <charconv>
#include <cmath>

#include "mmm_geometry.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/forward_kinematics.hpp"

namespace mmmsim::converters {
namespace {

using Eigen::Vector3d;

constexpr double kToeForward = 0.10;  // toe End Site, fraction of H in front of the ankle

// BVH axes of an MMM vector: x = the subject's left, y = up, z = forward.
Vector3d toBvh(const Vector3d& v_mmm) { return {-v_mmm.x(), v_mmm.z(), v_mmm.y()}; }

class Out {
 public:
  explicit Out(std::string& s) : s_(s) {}
  void number(double v) {
    if (v == 0) v = 0;  // no "-0"
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    s_.append(buffer, ptr);
  }
  void vec(const Vector3d& v) {
    for (int k = 0; k < 3; ++k) {
      s_ += ' ';
      number(v[k]);
    }
  }
  void indent(int depth) { s_.append(static_cast<size_t>(depth), '\t'); }
  std::string& s_;
};

}  // namespace

MmmBvhText formatMmmAsBvh(const Motion& motion, const MmmToBvhOptions& options) {
  const LayoutPtr& layout = mmmLayout();
  if (!motion.layout || motion.layout->name() != layout->name() || motion.dof() != layout->dof())
    throw InputError("BVH writer: expected a motion in the mmm layout (52 DoF), got " +
                     (motion.layout ? motion.layout->name() : std::string("no layout")));
  if (motion.frameCount() == 0) throw InputError("BVH writer: the motion has no frames");
  const double mm = bvhUnitToMm(options.unit);
  if (!(mm > 0) || options.unit == BvhUnit::CmuAsf) throw UsageError("BVH writer: the unit must be mm, cm, m or inch");
  if (!(options.height_m > 0.3 && options.height_m < 3.0)) throw UsageError("BVH writer: height must be in (0.3, 3) m");
  for (int f = 0; f < motion.frameCount(); ++f)
    for (int i = 0; i < motion.dof(); ++i)
      if (!std::isfinite(motion.frames(f, i)))
        throw InputError("BVH writer: frame " + std::to_string(f) + ", " + layout->componentName(i) + " is not finite; refusing to write it");

  const detail::MmmGeometry g = detail::mmmGeometry(options.height_m);
  const models::ModelDescription& d = g.description;
  const std::vector<models::Pose> zero = models::forwardKinematics(d, Eigen::VectorXd::Zero(d.dof()));
  const double H_mm = options.height_m * 1000.0;
  MmmBvhText result;
  std::string& s = result.text;
  Out out(s);
  const int n_seg = static_cast<int>(g.segments.size());
  // Children of each segment, and End Sites of the leaves.
  std::vector<std::vector<int>> children(n_seg);
  for (int i = 0; i < n_seg; ++i)
    if (g.segments[i].parent >= 0) children[g.segments[i].parent].push_back(i);
  auto endSite = [&](int i) -> Vector3d {  // MMM vector from the joint, mm
    const std::string& name = g.segments[i].name;
    const std::string site = name == "SB" ? "score_HeadTop" : name == "LW" ? "score_LFingertip" : name == "RW" ? "score_RFingertip" : "";
    if (!site.empty()) return 1000.0 * (models::siteWorldPosition(d, zero, site) - zero[g.segments[i].body].p_m);
    const Vector3d sole = 1000.0 * (models::siteWorldPosition(d, zero, std::string("score_") + name[0] + "Sole") - zero[g.segments[i].body].p_m);
    return {0.0, kToeForward * H_mm, sole.z()};
  };

  s += "HIERARCHY\n";
  // Depth-first with an explicit stack of (segment, closing?) entries.
  std::vector<std::pair<int, bool>> stack{{0, false}};
  std::vector<int> order;  // segments in the order their channels appear
  int depth = 0;
  while (!stack.empty()) {
    const auto [i, closing] = stack.back();
    stack.pop_back();
    if (closing) {
      --depth;
      out.indent(depth);
      s += "}\n";
      continue;
    }
    const detail::MmmSegment& seg = g.segments[i];
    order.push_back(i);
    out.indent(depth);
    s += seg.parent < 0 ? "ROOT " : "JOINT ";
    s += d.body(seg.body).name;
    s += '\n';
    out.indent(depth);
    s += "{\n";
    ++depth;
    out.indent(depth);
    s += "OFFSET";
    const Vector3d offset_mm = seg.parent < 0 ? Vector3d::Zero() : Vector3d(1000.0 * (zero[seg.body].p_m - zero[g.segments[seg.parent].body].p_m));
    out.vec(toBvh(offset_mm) / mm);
    s += '\n';
    out.indent(depth);
    s += seg.parent < 0 ? "CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n"
                        : "CHANNELS 3 Xrotation Yrotation Zrotation\n";
    stack.push_back({i, true});
    if (children[i].empty()) {
      out.indent(depth);
      s += "End Site\n";
      out.indent(depth);
      s += "{\n";
      out.indent(depth + 1);
      s += "OFFSET";
      out.vec(toBvh(endSite(i)) / mm);
      s += '\n';
      out.indent(depth);
      s += "}\n";
    }
    for (auto c = children[i].rbegin(); c != children[i].rend(); ++c) stack.push_back({*c, false});
  }

  const TimingInfo timing = timingOf(motion);
  double frame_time_s = timing.rate_hz > 0 ? 1.0 / timing.rate_hz : 0.01;
  if (motion.frameCount() < 2) result.warnings.push_back("one frame: Frame Time set to 0.01 s");
  if (!timing.regular)
    result.warnings.push_back("timestamps are irregular (steps " + formatNumber(timing.min_step_ms) + " … " + formatNumber(timing.max_step_ms) +
                              " ms); BVH holds one Frame Time, the median step " + formatNumber(frame_time_s * 1000.0) + " ms");
  if (!motion.timestamps_ms.empty() && motion.timestamps_ms.front() != 0)
    result.warnings.push_back("the motion starts at " + formatNumber(motion.timestamps_ms.front()) + " ms; BVH frames start at 0");
  s += "MOTION\nFrames: " + std::to_string(motion.frameCount()) + "\nFrame Time: ";
  out.number(frame_time_s);
  s += '\n';
  constexpr double kDeg = 180.0 / M_PI;
  for (int f = 0; f < motion.frameCount(); ++f) {
    const double* row = motion.frames.row(f).data();
    bool first = true;
    auto put = [&](double v) {
      if (!first) s += ' ';
      first = false;
      out.number(v);
    };
    for (int i : order) {
      const detail::MmmSegment& seg = g.segments[i];
      if (seg.parent < 0) {
        const Vector3d p = toBvh(Vector3d(row[0], row[1], row[2])) / mm;
        for (int k = 0; k < 3; ++k) put(p[k]);
      }
      Vector3d q = Vector3d::Zero();
      int c = seg.offset;
      for (int a = 0; a < 3; ++a)
        if (seg.free[a]) q[a] = row[c++];
      put(-q[0] * kDeg);
      put(q[1] * kDeg);
      put(q[2] * kDeg);
    }
    s += '\n';
  }
  return result;
}

std::vector<std::string> writeMmmAsBvh(const std::filesystem::path& path, const Motion& motion, const MmmToBvhOptions& options) {
  MmmBvhText t = formatMmmAsBvh(motion, options);
  writeFileAtomically(path, t.text);
  return t.warnings;
}

}  // namespace mmmsim::converters
