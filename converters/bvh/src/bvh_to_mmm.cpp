#include "mmmsim/converters/bvh_to_mmm.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "mmm_geometry.hpp"
#include "mmmsim/core/body_height.hpp"
#include "reduced_joints.hpp"
#include "mmmsim/converters/bvh_fk.hpp"
#include "mmmsim/converters/kit_root_rotation.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/forward_kinematics.hpp"

namespace mmmsim::converters {
namespace {

using detail::MmmGeometry;
using detail::MmmSegment;
using detail::minimalRotation;
using detail::projectRotation;
using detail::twistToHingePlane;
using Eigen::Matrix3d;
using Eigen::Vector3d;

template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(std::string_view(parts)), ...);
  return s;
}

struct SegmentMap {
  int bvh = -1;      ///< BVH joint giving the frame; −1 = unmapped (angles 0)
  BvhPointRef end;   ///< far end of the segment, joint = −1 when none
  bool bone = false;
  Matrix3d Q = Matrix3d::Identity();  ///< rest alignment: M_zero-aligned = B_rest · Q
};

Vector3d pointOf(const BvhPose& pose, const BvhPointRef& r) {
  return r.end_site >= 0 ? pose.p_world_end_site[r.end_site] : pose.p_world_joint[r.joint];
}

// Rest-pose position of an MMM joint in the BVH (the hip midpoint for the root), file units.
struct RestPoints {
  const BvhPose& pose;
  const std::vector<SegmentMap>& maps;
  int rt, lh, rh;
  bool hips;
  Vector3d at(int s) const {
    if (s == rt && hips) return 0.5 * (pose.p_world_joint[maps[lh].bvh] + pose.p_world_joint[maps[rh].bvh]);
    return pose.p_world_joint[maps[s].bvh];
  }
};

// Body height (file units) that best matches the MMM's proportions: least squares over the
// lever arms that carry the compared points — root→skull base, root→shoulders, shoulder→elbow→
// wrist, hip→knee→ankle (segment sums, so the rest pose does not matter for limbs).
double fittedHeightUnits(const MmmGeometry& g, double height_m, const RestPoints& rest) {
  const std::vector<std::vector<std::string>> chains = {{"RT", "SB"}, {"RT", "LS"}, {"RT", "RS"}, {"LS", "LE", "LW"},
                                                        {"RS", "RE", "RW"}, {"LH", "LK", "LA"}, {"RH", "RK", "RA"}};
  double num = 0, den = 0;
  for (const auto& chain : chains) {
    double bvh_len = 0, mmm_fraction = 0;
    bool mapped = true;
    for (size_t i = 0; i + 1 < chain.size() && mapped; ++i) {
      const int a = g.segment(chain[i]), b = g.segment(chain[i + 1]);
      mapped = rest.maps[a].bvh >= 0 && rest.maps[b].bvh >= 0;
      if (!mapped) break;
      bvh_len += (rest.at(b) - rest.at(a)).norm();
      mmm_fraction += (g.segments[b].p_zero_m - g.segments[a].p_zero_m).norm() / height_m;
    }
    if (!mapped || bvh_len <= 0) continue;
    num += mmm_fraction * bvh_len;
    den += mmm_fraction * mmm_fraction;
  }
  return den > 0 ? num / den : 0.0;
}

// Segments are aligned in the rest pose, so it must stand along the mapping's up axis (a T- or
// A-pose). Some exporters' zero pose is no human pose (LAFAN1: every bone along its joint's x
// axis, legs and spine pointing the same way); converting from it gives nonsense, so refuse.
void requireUprightRest(const MmmGeometry& g, const RestPoints& rest, const Matrix3d& R_mmm_bvh, const BvhSkeleton& sk,
                        const std::string& mapping_name, const std::string& source) {
  constexpr double kMaxTiltDeg = 45;
  const auto tiltDeg = [&](const char* from, const char* to, double sign) {
    const int a = g.segment(from), b = g.segment(to);
    if (rest.maps[a].bvh < 0 || rest.maps[b].bvh < 0) return 0.0;
    const Vector3d v = R_mmm_bvh * (rest.at(b) - rest.at(a));
    if (v.norm() <= 0) return 0.0;
    return std::acos(std::clamp(sign * v.normalized().z(), -1.0, 1.0)) * 180.0 / M_PI;
  };
  for (const auto& [from, to, sign, what] : {std::tuple{"RT", "SB", 1.0, "root → head"}, {"LH", "LA", -1.0, "left hip → ankle"},
                                             {"RH", "RA", -1.0, "right hip → ankle"}}) {
    const double tilt = tiltDeg(from, to, sign);
    if (tilt > kMaxTiltDeg)
      throw InputError(source, 0, 0, cat("the BVH rest pose is not upright: ", what, " (", sk.joints[rest.maps[g.segment(to)].bvh].name, ") is ",
                                         formatNumber(std::round(tilt)), "° from ", sign > 0 ? "up" : "down", " in mapping '", mapping_name,
                                         "'; segments are aligned in the rest pose, which must be a standing T- or A-pose "
                                         "(re-export with such a rest pose, or give a mapping with the file's up and forward axes)"));
  }
}

}  // namespace

BvhToMmmResult bvhToMmm(const BvhMotion& bvh, const BvhSkeletonMapping& mapping, const BvhToMmmOptions& options,
                        const std::string& source) {
  const BvhSkeleton& sk = bvh.skeleton;
  if (bvh.frameCount() == 0) throw InputError(source, 0, 0, "the BVH motion has no frames");
  BvhToMmmResult out;
  out.bvh_height_units = bvhRestExtent(sk, mapping.up_axis);
  if (!(out.bvh_height_units > 0)) throw InputError(source, 0, 0, "the BVH rest pose has no height along its up axis");
  out.unit = options.unit.value_or(mapping.unit);
  if (out.unit == BvhUnit::Auto) out.unit = bvhGuessUnit(sk, mapping.up_axis);
  const bool unit_known = bvhUnitToMm(out.unit) > 0;

  // The mapping against the MMM's segments (geometry at a nominal height first: only directions
  // and proportions are needed until the height is known).
  MmmGeometry g = detail::mmmGeometry(kDefaultBodyHeight_m);
  const int n_seg = static_cast<int>(g.segments.size());
  std::vector<SegmentMap> maps(n_seg);
  std::set<int> used;
  for (const BvhJointMap& jm : mapping.joints) {
    const int s = g.segment(jm.mmm);
    if (s < 0) throw InputError(mapping.source, 0, 0, cat("unknown MMM joint ", jm.mmm));
    maps[s].bvh = resolveBvhPoint(sk, jm.bvh, mapping.source, source).joint;
    used.insert(maps[s].bvh);
    if (!jm.end.empty()) maps[s].end = resolveBvhPoint(sk, jm.end, mapping.source, source);
    maps[s].bone = jm.align == BvhAlign::Bone;
  }
  const int rt = g.segment("RT"), lh = g.segment("LH"), rh = g.segment("RH");
  if (maps[rt].bvh < 0) throw InputError(mapping.source, 0, 0, "the mapping must map the MMM root RT");
  for (int j = 0; j < sk.jointCount(); ++j)
    if (!used.count(j)) out.unmapped_bvh_joints.push_back(sk.joints[j].name);
  const bool hips = maps[lh].bvh >= 0 && maps[rh].bvh >= 0;
  BvhPose pose;
  bvhForwardKinematics(sk, nullptr, pose);
  const RestPoints rest{pose, maps, rt, lh, rh, hips};
  requireUprightRest(g, rest, mapping.R_mmm_bvh, sk, mapping.name, source);

  // Height and scale: the BVH is scaled so that its fitted height is the MMM's.
  double fitted_units = fittedHeightUnits(g, kDefaultBodyHeight_m, rest);
  if (!(fitted_units > 0)) {
    fitted_units = out.bvh_height_units;
    out.warnings.push_back("too few limbs mapped to fit the body height: using the rest-pose height");
  }
  if (options.height_m) {
    out.height_m = *options.height_m;
  } else if (unit_known) {
    out.height_m = fitted_units * bvhUnitToMm(out.unit) / 1000.0;
  } else {
    out.height_m = kDefaultBodyHeight_m;
    out.warnings.push_back(cat("BVH length unit unknown (rest height ", formatNumber(out.bvh_height_units),
                               " file units fits no length unit): skeleton scaled to an MMM of 1.75 m"));
  }
  if (!(out.height_m > 0.3 && out.height_m < 3.0))
    throw InputError(source, 0, 0, cat("MMM height ", formatNumber(out.height_m), " m is implausible (BVH fitted height ",
                                       formatNumber(fitted_units), " ", bvhUnitName(out.unit), "); give the height or the unit"));
  out.mm_per_unit = (options.height_m || !unit_known) ? 1000.0 * out.height_m / fitted_units : bvhUnitToMm(out.unit);
  g = detail::mmmGeometry(out.height_m);

  // Look-ahead pairs: a 3-DoF joint turns its twist so its hinge child can follow (shoulder →
  // elbow, hip → knee); the elbow's forearm twist β serves the hand orientation (elbow → wrist).
  std::vector<int> hinge_child(n_seg, -1), wrist_child(n_seg, -1);
  for (const auto& [parent, child] : {std::pair{"LS", "LE"}, {"RS", "RE"}, {"LH", "LK"}, {"RH", "RK"}}) {
    const int p = g.segment(parent), c = g.segment(child);
    if (maps[p].bvh >= 0 && maps[c].bvh >= 0) hinge_child[p] = c;
  }
  for (const auto& [elbow, wrist] : {std::pair{"LE", "LW"}, {"RE", "RW"}}) {
    const int e = g.segment(elbow), w = g.segment(wrist);
    if (maps[e].bvh >= 0 && maps[w].bvh >= 0) wrist_child[e] = w;
  }

  // Rest-pose alignment (a hinge parent's twist is set so its child's rest bone lies in the
  // hinge plane, as in every frame).
  const Matrix3d& C = mapping.R_mmm_bvh;
  if (hips) {
    Vector3d lateral = C * (pose.p_world_joint[maps[rh].bvh] - pose.p_world_joint[maps[lh].bvh]);
    lateral.z() = 0;
    if (lateral.norm() > 1e-9 * out.bvh_height_units) {
      const Vector3d x = lateral.normalized(), z = Vector3d::UnitZ();
      maps[rt].Q.col(0) = x;
      maps[rt].Q.col(1) = z.cross(x);
      maps[rt].Q.col(2) = z;
    }
  }
  for (int s = 0; s < n_seg; ++s) {
    if (s == rt) continue;
    const Matrix3d& Q_parent = maps[g.segments[s].parent].Q;
    SegmentMap& m = maps[s];
    if (m.bvh < 0) {
      m.Q = Q_parent;
    } else if (m.bone) {
      const Vector3d bone = C * (pointOf(pose, m.end) - pose.p_world_joint[m.bvh]);
      if (bone.norm() < 1e-9 * out.bvh_height_units) {
        out.warnings.push_back(cat("MMM ", g.segments[s].name, ": BVH bone ", sk.joints[m.bvh].name, " → end has no length; aligned as \"none\""));
        m.bone = false;
      } else {
        m.Q = minimalRotation(Q_parent * g.segments[s].direction, bone.normalized()) * Q_parent;
        const int c = hinge_child[s];
        if (c >= 0 && maps[c].bone) {
          const Vector3d child_bone = C * (pointOf(pose, maps[c].end) - pose.p_world_joint[maps[c].bvh]);
          if (child_bone.norm() > 1e-9 * out.bvh_height_units) m.Q = twistToHingePlane(m.Q, g.segments[s].direction, child_bone.normalized());
        }
      }
    }
  }

  // Frames.
  const LayoutPtr& layout = mmmLayout();
  const int frames = bvh.frameCount();
  out.motion = Motion(layout, frames);
  out.residual_rad = FrameMatrix::Zero(frames, static_cast<int>(layout->joints().size()));
  std::vector<Matrix3d> M_world(n_seg), M_target(n_seg);
  std::vector<Vector3d> hint(n_seg, Vector3d::Zero());
  std::vector<bool> done(n_seg, false);
  const double k = out.mm_per_unit;
  for (int f = 0; f < frames; ++f) {
    bvhForwardKinematics(sk, bvh.values.row(f).data(), pose);
    double* row = out.motion.frames.row(f).data();
    out.motion.timestamps_ms[f] = f * bvh.frame_time_s * 1000.0;
    const Vector3d p_root = k * (C * rest.at(rt));
    for (int c = 0; c < 3; ++c) row[c] = p_root[c];
    // What the BVH asks of every mapped segment, in the world.
    for (int s = 0; s < n_seg; ++s) {
      const SegmentMap& m = maps[s];
      if (m.bvh < 0) continue;
      M_target[s] = C * pose.R_world_joint[m.bvh] * C.transpose() * m.Q;
      if (m.bone) {
        const Vector3d actual = C * (pointOf(pose, m.end) - pose.p_world_joint[m.bvh]);
        if (actual.norm() > 1e-12) M_target[s] = minimalRotation(M_target[s] * g.segments[s].direction, actual.normalized()) * M_target[s];
      }
    }
    std::fill(done.begin(), done.end(), false);
    for (int s = 0; s < n_seg; ++s) {
      const MmmSegment& seg = g.segments[s];
      const SegmentMap& m = maps[s];
      const Matrix3d M_parent = seg.parent < 0 ? Matrix3d::Identity() : M_world[seg.parent];
      if (m.bvh < 0) {
        M_world[s] = M_parent;
        continue;
      }
      Vector3d q;
      if (done[s]) {
        q = hint[s];  // set by the elbow's look-ahead
      } else {
        Matrix3d target = M_target[s];
        if (hinge_child[s] >= 0) {
          const int c = hinge_child[s];
          target = twistToHingePlane(target, seg.direction, M_target[c] * g.segments[c].direction);
        }
        q = projectRotation(M_parent.transpose() * target, seg, hint[s]);
        if (wrist_child[s] >= 0) {
          // Forearm twist β and the wrist's (α, γ) from the hand's orientation: after the
          // elbow's flexion α what is left is Rz(β)·Rx(α_w)·Ry(γ_w), a Z'X'Y' triple.
          const int w = wrist_child[s];
          const Matrix3d rest_of_arm = (M_parent * Rx(q[0])).transpose() * M_target[w];
          const Vector3d zxy = nearestEulerAngles(kZXY, rest_of_arm, Vector3d(hint[s][1], hint[w][0], hint[w][2]));
          q[1] = zxy[0];
          hint[w] = Vector3d(zxy[1], 0.0, zxy[2]);
          done[w] = true;
        }
      }
      const Matrix3d R_reached = composeEuler(kXZY, q);
      hint[s] = q;
      M_world[s] = M_parent * R_reached;
      out.residual_rad(f, seg.layout_joint) = rotationDistance(M_target[s], M_world[s]);
      int i = seg.offset;
      for (int a = 0; a < 3; ++a)
        if (seg.free[a]) row[i++] = q[a];
    }
  }
  if (!out.unmapped_bvh_joints.empty()) {
    std::string list;
    for (const std::string& n : out.unmapped_bvh_joints) list += (list.empty() ? "" : ", ") + n;
    out.warnings.push_back(cat("BVH joints no MMM joint takes its frame from (their rotation is folded into the next mapped segment or lost): ", list));
  }
  return out;
}

BvhMmmAgreement compareBvhWithMmm(const BvhMotion& bvh, const BvhSkeletonMapping& mapping, const BvhToMmmResult& result,
                                  const std::string& source) {
  const MmmGeometry g = detail::mmmGeometry(result.height_m);
  BvhMmmAgreement a;
  std::vector<BvhPointRef> refs;
  std::vector<int> sites;
  for (const BvhPointPair& p : mapping.compare) {
    refs.push_back(resolveBvhPoint(bvh.skeleton, p.bvh, mapping.source, source));
    a.names.push_back(p.name);
    // siteWorldPosition validates the name; probe once on the zero pose.
    (void)models::siteWorldPosition(g.description, models::forwardKinematics(g.description, Eigen::VectorXd::Zero(g.description.dof())), p.mmm_site);
  }
  const size_t n = refs.size();
  std::vector<double> sum_sq(n, 0.0);
  a.max_mm.assign(n, 0.0);
  BvhPose pose;
  std::vector<models::Pose> poses;
  const Matrix3d& C = mapping.R_mmm_bvh;
  const int frames = std::min(bvh.frameCount(), result.motion.frameCount());
  double all_sq = 0;
  for (int f = 0; f < frames; ++f) {
    bvhForwardKinematics(bvh.skeleton, bvh.values.row(f).data(), pose);
    models::forwardKinematics(g.description, detail::qposOf(g, result.motion.frames.row(f).data()), poses);
    for (size_t i = 0; i < n; ++i) {
      const Vector3d p_bvh_mm = result.mm_per_unit * (C * pointOf(pose, refs[i]));
      const Vector3d p_mmm_mm = 1000.0 * models::siteWorldPosition(g.description, poses, mapping.compare[i].mmm_site);
      const double e = (p_bvh_mm - p_mmm_mm).norm();
      sum_sq[i] += e * e;
      all_sq += e * e;
      a.max_mm[i] = std::max(a.max_mm[i], e);
      a.max_mm_all = std::max(a.max_mm_all, e);
    }
  }
  for (size_t i = 0; i < n; ++i) a.rms_mm.push_back(frames ? std::sqrt(sum_sq[i] / frames) : 0.0);
  a.rms_mm_all = (frames && n) ? std::sqrt(all_sq / (frames * static_cast<double>(n))) : 0.0;
  return a;
}

}  // namespace mmmsim::converters
