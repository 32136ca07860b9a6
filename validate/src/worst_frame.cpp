#include "mmmsim/validate/worst_frame.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mmmsim/validate/report.hpp"

namespace mmmsim::validate {

const Violation* violationToPicture(const CheckResult& result) {
  const Violation* best = nullptr;
  for (const Violation& v : result.violations)
    if (v.code == ReasonCode::SelfCollision && (!best || v.excess > best->excess)) best = &v;
  if (best) return best;
  // Else the worst finding with a pose: about a joint, or (legged robots) a geom, a foot or the
  // whole robot off the floor.
  for (const Violation* v : worstViolations(result, result.violations.size()))
    if ((v->joint >= 0 || v->geom_a >= 0 || v->site >= 0 || v->code == ReasonCode::Floating || v->code == ReasonCode::Balance) &&
        v->code != ReasonCode::NonFinite)
      return v;
  return nullptr;
}

std::vector<int> geomsBelow(const mjModel& m, int body) {
  std::vector<int> out;
  for (int g = 0; g < m.ngeom; ++g) {
    for (int b = m.geom_bodyid[g]; b > 0; b = m.body_parentid[b])
      if (b == body) {
        out.push_back(g);
        break;
      }
  }
  return out;
}

std::optional<WorstFrameScene> worstFrameScene(const CheckResult& result, const CheckInput& in, std::string* why_not) {
  const Violation* v = violationToPicture(result);
  const auto none = [why_not](const char* why) {
    if (why_not) *why_not = why;
    return std::nullopt;
  };
  if (!v) return none(result.pass ? "the check passed: no frame to show" : "no finding has a pose to show");
  const Trajectory& t = *in.trajectory;
  const mjModel& model = *in.model;
  const int k = std::clamp(v->frame_worst, 0, t.frameCount() - 1);
  const int k1 = std::min(k + 1, t.frameCount() - 1);
  Eigen::VectorXd q = t.q.row(k).transpose();
  if (v->worst_fraction > 0) q += v->worst_fraction * (t.q.row(k1).transpose() - q);
  if (!q.allFinite()) return none("the worst frame has non-finite values");

  std::set<int> hot;
  std::string what;
  if (v->geom_a >= 0) {
    hot = {v->geom_a, v->geom_b};
    what = fmt::format("{} / {}: distance {:.1f} mm", geomName(model, v->geom_a), geomName(model, v->geom_b), v->value);
  } else if (v->site >= 0) {
    for (int g : geomsBelow(model, model.site_bodyid[v->site])) hot.insert(g);
    what = fmt::format("{} {}: {:.4g} {} (limit {:.4g})", codeName(v->code), siteName(model, v->site), v->value, unitOf(*v, t), v->limit);
  } else if (v->joint < 0) {  // FLOATING, BALANCE: the feet
    if (in.ground)
      for (const GroundFoot& f : in.ground->feet) hot.insert(f.geoms.begin(), f.geoms.end());
    what = fmt::format("{}: {:.4g} {} (limit {:.4g})", codeName(v->code), v->value, unitOf(*v, t), v->limit);
  } else {
    for (int g : geomsBelow(model, model.jnt_bodyid[t.joints[v->joint].joint_id])) hot.insert(g);
    what = fmt::format("{} {}: {:.4g} {} (limit {:.4g})", codeName(v->code), t.joints[v->joint].name, v->value, unitOf(*v, t), v->limit);
  }
  const std::string when = v->worst_fraction > 0 ? fmt::format("between frames {} and {} ({:.0f} %)", k, k1, 100 * v->worst_fraction)
                                                 : fmt::format("frame {}", k);
  WorstFrameScene scene;
  scene.qpos = Eigen::Map<const Eigen::VectorXd>(model.qpos0, model.nq);
  for (int j = 0; j < t.jointCount(); ++j) scene.qpos[t.joints[j].qpos_adr] = q[j];
  scene.hot_geoms.assign(hot.begin(), hot.end());
  scene.caption = what + " at " + when;
  return scene;
}

}  // namespace mmmsim::validate
