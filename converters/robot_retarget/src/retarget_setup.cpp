// The retargeting's setup, measured from both models in their zero poses (see retarget_setup.hpp).
#include "retarget_setup.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "mmmsim/core/error.hpp"

namespace mmmsim::converters::robot_retarget_detail {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

/// The lowest world z of a collision geom after mj_kinematics (spheres, capsules, cylinders, boxes;
/// other shapes by their bounding sphere).
double lowestPoint_m(const mjModel& m, const mjData& d, int g) {
  const double* R = d.geom_xmat + 9 * g;  // row 2 = world z of the local axes
  const double* s = m.geom_size + 3 * g;
  const double z = d.geom_xpos[3 * g + 2];
  switch (m.geom_type[g]) {
    case mjGEOM_SPHERE: return z - s[0];
    case mjGEOM_CAPSULE: return z - std::abs(R[8]) * s[1] - s[0];
    case mjGEOM_CYLINDER: return z - std::abs(R[8]) * s[1] - s[0] * std::sqrt(std::max(0.0, 1 - R[8] * R[8]));
    case mjGEOM_BOX: return z - std::abs(R[6]) * s[0] - std::abs(R[7]) * s[1] - std::abs(R[8]) * s[2];
    default: return z - m.geom_rbound[g];
  }
}

/// The MMM point a landmark of this MMM body is measured at: the hand centre, the head top, the
/// sole under the ankle; other bodies at their joint centre.
std::string mmmLandmarkSite(const std::string& mmm_body) {
  static const std::map<std::string, std::string> sites{{"LW", "score_LHand"}, {"RW", "score_RHand"}, {"BUN", "score_HeadTop"},
                                                        {"LA", "score_LSole"}, {"RA", "score_RSole"}};
  const auto it = sites.find(mmm_body);
  return it == sites.end() ? std::string() : it->second;
}

/// The segment a landmark is measured from: hands and the head from the torso, the rest from the pelvis.
std::string landmarkRoot(const std::string& segment) {
  return segment.rfind("hand_", 0) == 0 || segment == "head" ? "torso" : "pelvis";
}

}  // namespace

Vector3d soleCentre(const mjData& d, const SoleSphere& s) {
  const Eigen::Map<const RowMat3> R(d.geom_xmat + 9 * s.geom);
  return Eigen::Map<const Vector3d>(d.geom_xpos + 3 * s.geom) + R * s.offset_geom_m;
}

Vector3d robotPoint(const mjData& d, const RobotPoint& p) {
  return p.site >= 0 ? Vector3d(Eigen::Map<const Vector3d>(d.site_xpos + 3 * p.site))
                     : Vector3d(Eigen::Map<const Vector3d>(d.xpos + 3 * p.body));
}

Setup buildSetup(const sim::Model& robot, const LayoutPtr& layout, const models::RobotDefinition& def, MmmPoser& mmm,
                 const Eigen::VectorXd& reference_row, double limit_margin) {
  const mjModel& m = *robot.get();
  const std::string& src = def.source;
  auto requireBody = [&](const std::string& name, const std::string& key) {
    const int b = robot.bodyId(name);
    if (b <= 0) throw InputError(src + ": " + key + ": the robot model has no body '" + name + "'");
    return b;
  };
  auto requireSite = [&](const std::string& name, const std::string& key) {
    const int s = robot.siteId(name);
    if (s < 0) throw InputError(src + ": " + key + ": the robot model has no site '" + name + "'");
    return s;
  };
  Setup s;
  s.model = &robot;
  s.layout = layout;
  const int n = layout->dof();
  s.lower.resize(n), s.upper.resize(n);
  for (int i = 0; i < n; ++i) {
    const int j = robot.jointId(layout->componentName(i));
    if (j < 0) throw InputError(src + ": the robot model has no joint '" + layout->componentName(i) + "'");
    s.qpos_adr.push_back(m.jnt_qposadr[j]);
    s.dof_adr.push_back(m.jnt_dofadr[j]);
    s.scale.push_back(layout->componentKind(i) == JointKind::Translation ? 1e-3 : 1.0);
    const bool limited = m.jnt_limited[j] != 0;
    s.lower[i] = limited ? m.jnt_range[2 * j] : -std::numeric_limits<double>::infinity();
    s.upper[i] = limited ? m.jnt_range[2 * j + 1] : std::numeric_limits<double>::infinity();
    if (limited && s.upper[i] - s.lower[i] > 2 * limit_margin) s.lower[i] += limit_margin, s.upper[i] -= limit_margin;
  }
  s.base_x = layout->componentIndex("base_x"), s.base_y = layout->componentIndex("base_y"), s.base_z = layout->componentIndex("base_z");
  s.R_robot_mmm = def.R_mmm_robot().transpose();
  if (!def.floor_geom.empty()) {
    const int g = robot.geomId(def.floor_geom);
    if (g < 0) throw InputError(src + ": floor.geom: the robot model has no geom '" + def.floor_geom + "'");
    s.floor_z_m = m.geom_pos[3 * g + 2];
  }

  // The robot's reference pose (default: every layout joint 0; the others at qpos0), then lifted so that the
  // lowest foot geom (every collision geom of the robot when the definition has no feet) touches the floor.
  sim::Data data(robot);
  mjData& d = *data.get();
  for (int i = 0; i < m.nq; ++i) d.qpos[i] = m.qpos0[i];
  if (reference_row.size() != 0 && reference_row.size() != n)
    throw std::invalid_argument("robot retargeting: the reference row has " + std::to_string(reference_row.size()) + " values, the layout " +
                                std::to_string(n));
  for (int i = 0; i < n; ++i)
    d.qpos[s.qpos_adr[static_cast<size_t>(i)]] = reference_row.size() ? reference_row[i] * s.scale[static_cast<size_t>(i)] : 0.0;
  if (s.base_z >= 0) d.qpos[s.qpos_adr[static_cast<size_t>(s.base_z)]] = 0.0;
  mj_kinematics(&m, &d);
  // The foot geoms that can meet the floor: the definition's sole geoms and every colliding geom of
  // a foot body (contype/conaffinity or in a <pair>: what GROUND_PENETRATION checks; G1: also the
  // foot boxes, 2.5 mm in the floor at `home`).
  std::vector<int> foot_geoms;
  for (const models::FootDefinition& f : def.feet)
    for (const std::string& gname : f.geoms) {
      const int g = robot.geomId(gname);
      if (g < 0) throw InputError(src + ": feet: the robot model has no geom '" + gname + "'");
      foot_geoms.push_back(g);
    }
  std::vector<char> colliding(static_cast<size_t>(m.ngeom), 0);
  for (int g = 0; g < m.ngeom; ++g) colliding[static_cast<size_t>(g)] = m.geom_contype[g] || m.geom_conaffinity[g];
  for (int p = 0; p < m.npair; ++p) colliding[static_cast<size_t>(m.pair_geom1[p])] = colliding[static_cast<size_t>(m.pair_geom2[p])] = 1;
  for (int g = 0; g < m.ngeom; ++g) {
    if (!colliding[static_cast<size_t>(g)] || std::find(foot_geoms.begin(), foot_geoms.end(), g) != foot_geoms.end()) continue;
    for (const models::FootDefinition& f : def.feet)
      if (m.geom_bodyid[g] == robot.bodyId(f.body)) foot_geoms.push_back(g);
  }
  double lowest = std::numeric_limits<double>::infinity();
  for (int g : foot_geoms) {
    lowest = std::min(lowest, lowestPoint_m(m, d, g));
    const int body = m.geom_bodyid[g];
    const double* size = m.geom_size + 3 * g;
    if (m.geom_type[g] == mjGEOM_CAPSULE) {
      s.soles.push_back({g, body, Vector3d(0, 0, size[1]), size[0]});
      s.soles.push_back({g, body, Vector3d(0, 0, -size[1]), size[0]});
    } else if (m.geom_type[g] == mjGEOM_BOX) {
      for (int c = 0; c < 8; ++c)
        s.soles.push_back({g, body, Vector3d((c & 1 ? 1 : -1) * size[0], (c & 2 ? 1 : -1) * size[1], (c & 4 ? 1 : -1) * size[2]), 0.0});
    } else {
      s.soles.push_back({g, body, Vector3d::Zero(), m.geom_type[g] == mjGEOM_SPHERE ? size[0] : m.geom_rbound[g]});
    }
  }
  if (def.feet.empty())
    for (int g = 0; g < m.ngeom; ++g)
      if (m.geom_bodyid[g] > 0) lowest = std::min(lowest, lowestPoint_m(m, d, g));
  if (s.base_z >= 0 && std::isfinite(lowest)) {
    s.robot_standing_base_z_m = s.floor_z_m - lowest;
    d.qpos[s.qpos_adr[static_cast<size_t>(s.base_z)]] = s.robot_standing_base_z_m;
    mj_kinematics(&m, &d);
  }
  s.zero_row_qpos = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) s.zero_row_qpos[i] = d.qpos[s.qpos_adr[static_cast<size_t>(i)]];

  // Segments: C = R_mmm_robot · R_rw_b0 · R_mw_s0ᵀ, so that the target A·R_mw_s·C is the robot body's
  // own zero-pose orientation when the MMM is in its zero pose (R_mw_s0 = I for every MMM body).
  mmm.poseZero();
  std::map<std::string, int> segment_index;
  for (const auto& [key, c] : def.segments) {
    AlignedSegment a;
    a.name = key;
    a.mmm_body = c.mmm_body;
    a.robot_body = requireBody(c.robot_body, "segments." + key);
    MmmPoint mp;
    try {
      mp = mmm.point(c.mmm_body, "");
    } catch (const std::invalid_argument& e) {
      throw InputError(src + ": segments." + key + ": " + e.what());
    }
    const Matrix3d R_rw_b0 = Eigen::Map<const RowMat3>(d.xmat + 9 * a.robot_body);
    a.C = s.R_robot_mmm.transpose() * R_rw_b0 * mmm.R_world_body(mp.body).transpose();
    a.weight = c.weight;
    segment_index[key] = static_cast<int>(s.segments.size());
    s.segments.push_back(a);
    s.segment_mmm.push_back(mp);
  }
  const auto pelvis = segment_index.find("pelvis");
  if (pelvis == segment_index.end()) throw InputError(src + ": segments: a 'pelvis' segment is needed for retargeting");
  s.pelvis_segment = pelvis->second;
  s.pelvis_body = s.segments[static_cast<size_t>(pelvis->second)].robot_body;
  s.mmm_root = s.segment_mmm[static_cast<size_t>(pelvis->second)];
  s.p_rw_pelvis_ref = Eigen::Map<const Vector3d>(d.xpos + 3 * s.pelvis_body);
  {
    mj_comPos(&m, &d);  // mj_jacBody needs the subtree centres of this configuration
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac(3, m.nv);
    mj_jacBody(&m, &d, jac.data(), nullptr, s.pelvis_body);
    for (int axis = 0; axis < 3; ++axis) {
      double largest = 0;
      for (int dof : s.dof_adr) largest = std::max(largest, std::abs(jac(axis, dof)));
      s.pelvis_axes[axis] = largest > 1e-9 ? 1.0 : 0.0;
    }
  }

  // Landmarks: the segments with a robot site, measured from their root segment.
  for (const auto& [key, c] : def.segments) {
    if (c.robot_site.empty()) continue;
    const auto root = segment_index.find(landmarkRoot(key));
    if (root == segment_index.end()) throw InputError(src + ": segments." + key + ": its root segment '" + landmarkRoot(key) + "' is missing");
    Landmark L;
    L.name = key;
    L.segment = segment_index.at(key);
    L.robot = {s.segments[static_cast<size_t>(L.segment)].robot_body, requireSite(c.robot_site, "segments." + key)};
    L.robot_root = {s.segments[static_cast<size_t>(root->second)].robot_body, -1};
    L.mmm = mmm.point(c.mmm_body, mmmLandmarkSite(c.mmm_body));
    L.mmm_root = s.segment_mmm[static_cast<size_t>(root->second)];
    const Vector3d v_robot_mmmaxes = s.R_robot_mmm.transpose() * (robotPoint(d, L.robot) - robotPoint(d, L.robot_root));
    const Vector3d v_human = mmm.p_world_m(L.mmm) - mmm.p_world_m(L.mmm_root);
    L.length_m = v_robot_mmmaxes.norm();
    L.ratio = v_human.norm() > 1e-9 ? L.length_m / v_human.norm() : 1.0;
    if (!(L.length_m > 1e-6)) L.length_m = 1.0;
    L.d_seg_m = mmm.R_world_body(L.mmm.body).transpose() * (v_robot_mmmaxes - L.ratio * v_human);
    s.landmarks.push_back(L);
  }

  // Pelvis: the standing heights give the leg ratio (the standing zero pose maps to the robot's).
  s.leg_length_m = s.robot_standing_base_z_m > 0 ? s.robot_standing_base_z_m : 1.0;
  s.leg_ratio = s.robot_standing_base_z_m > 0 ? s.robot_standing_base_z_m / mmm.standingRootHeight_m() : 1.0;

  for (const models::FootDefinition& f : def.feet) {
    Foot foot;
    foot.name = f.name;
    foot.robot = {requireBody(f.body, "feet." + f.name), requireSite(f.site, "feet." + f.name)};
    std::string mmm_body;
    for (const AlignedSegment& a : s.segments)
      if (a.robot_body == foot.robot.body) mmm_body = a.mmm_body;
    if (mmm_body.empty()) continue;  // no MMM foot: no stance detection for it
    foot.mmm_ankle = mmm.point(mmm_body, "");
    foot.mmm_sole = mmm.point(mmm_body, mmmLandmarkSite(mmm_body));
    foot.site_height_m = robotPoint(d, foot.robot).z() - s.floor_z_m;
    for (const std::string& gname : f.geoms) foot.geoms.push_back(robot.geomId(gname));  // resolved above
    foot.mmm_standing_ankle_m = mmm.p_world_m(foot.mmm_ankle).z();
    for (size_t k = 0; k < s.landmarks.size(); ++k)
      if (s.landmarks[k].robot.site == foot.robot.site) foot.landmark = static_cast<int>(k);
    s.feet.push_back(foot);
  }
  return s;
}

Eigen::Matrix3d flatOnFloor(const Setup& setup, int segment, const Eigen::Matrix3d& R_rw_body) {
  const Eigen::Matrix3d R_ref = setup.R_robot_mmm * setup.segments[static_cast<size_t>(segment)].C;
  const Eigen::Matrix3d turn = R_rw_body * R_ref.transpose();
  return Eigen::AngleAxisd(std::atan2(turn(1, 0), turn(0, 0)), Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_ref;
}

}  // namespace mmmsim::converters::robot_retarget_detail
