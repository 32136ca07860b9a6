#include "mmm_geometry.hpp"

#include <stdexcept>

#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mmm_model.hpp"

namespace mmmsim::converters::detail {
namespace {

int bodyOfComponent(const models::ModelDescription& d, const std::string& component) {
  for (int b = 0; b < d.bodyCount(); ++b)
    for (const models::JointDesc& j : d.body(b).joints)
      if (j.name == component) return b;
  throw std::logic_error("buildMmm has no joint " + component);
}

Eigen::Vector3d sitePosition(const models::ModelDescription& d, const std::vector<models::Pose>& poses, const std::string& site) {
  return models::siteWorldPosition(d, poses, site);
}

}  // namespace

int MmmGeometry::segment(const std::string& name) const {
  for (size_t i = 0; i < segments.size(); ++i)
    if (segments[i].name == name) return static_cast<int>(i);
  return -1;
}

MmmGeometry mmmGeometry(double height_m, double mass_kg) {
  models::MmmParams params;
  params.height_m = height_m;
  params.mass_kg = mass_kg;
  // Only the kinematics are needed: skip the sampled allowed-collision list where the builder
  // offers it (seconds of MuJoCo collision checks).
  if constexpr (requires { params.allowed_collisions; }) params.allowed_collisions = false;
  MmmGeometry g{models::buildMmm(params), {}, {}};
  const models::ModelDescription& d = g.description;
  const LayoutPtr& layout = mmmLayout();
  for (int i = 0; i < layout->dof(); ++i) {
    const int q = d.jointIndex(layout->componentName(i));
    if (q < 0) throw std::logic_error("buildMmm has no joint " + layout->componentName(i));
    g.qpos_of_component.push_back(q);
  }
  const std::vector<models::Pose> zero = models::forwardKinematics(d, Eigen::VectorXd::Zero(d.dof()));
  // Segments in body order (depth-first: parents first).
  std::vector<int> segment_of_body(d.bodyCount(), -1);
  std::vector<MmmSegment> unordered;
  for (int j = 0; j < static_cast<int>(layout->joints().size()); ++j) {
    const JointSpec& spec = layout->joints()[j];
    if (spec.kind != JointKind::Rotation) continue;
    MmmSegment s;
    s.layout_joint = j;
    s.name = spec.name;
    s.body = bodyOfComponent(d, spec.components.front());
    s.free = spec.free;
    s.offset = spec.offset;
    s.p_zero_m = zero[s.body].p_m;
    unordered.push_back(s);
  }
  for (int b = 0; b < d.bodyCount(); ++b)
    for (MmmSegment& s : unordered)
      if (s.body == b) {
        segment_of_body[b] = static_cast<int>(g.segments.size());
        g.segments.push_back(s);
      }
  for (MmmSegment& s : g.segments) {
    for (int b = d.body(s.body).parent; b >= 0 && s.parent < 0; b = d.body(b).parent) s.parent = segment_of_body[b];
    // Where the segment points in the zero pose: to its one child joint, to the midline child of
    // the thorax (the neck), to the head top / fingertip sites; feet point forward; the root up.
    const std::string site = s.name == "SB" ? "score_HeadTop" : s.name == "LW" ? "score_LFingertip" : s.name == "RW" ? "score_RFingertip" : "";
    Eigen::Vector3d to = Eigen::Vector3d::Zero();
    if (!site.empty()) {
      to = sitePosition(d, zero, site) - s.p_zero_m;
    } else if (s.name == "LA" || s.name == "RA") {
      to = Eigen::Vector3d::UnitY();
    } else if (s.name == "RT") {
      to = Eigen::Vector3d::UnitZ();
    } else {
      std::vector<int> children;
      for (int b = 0; b < d.bodyCount(); ++b)
        if (d.body(b).parent == s.body && segment_of_body[b] >= 0) children.push_back(b);
      int chosen = children.empty() ? -1 : children.front();
      for (int c : children)
        if (std::abs(zero[c].p_m.x() - s.p_zero_m.x()) < 1e-9) chosen = c;
      if (chosen < 0) throw std::logic_error("MMM joint " + s.name + " has no child to point at");
      to = zero[chosen].p_m - s.p_zero_m;
    }
    s.direction = to.normalized();
  }
  return g;
}

Eigen::VectorXd qposOf(const MmmGeometry& g, const double* row) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(g.description.dof());
  const LayoutPtr& layout = mmmLayout();
  for (int i = 0; i < layout->dof(); ++i)
    q[g.qpos_of_component[i]] = layout->componentKind(i) == JointKind::Translation ? row[i] * 1e-3 : row[i];
  return q;
}

}  // namespace mmmsim::converters::detail
