#pragma once
// The Unitree G1 of ../shared/data/robots/unitree_g1 as the ground checks' tests use it: the robot
// from its shipped definition, a clean standing trajectory (keyframe `home`, a small smooth arm
// motion) and a leg IK that moves one foot site without turning it (to push a foot into the floor
// or slide it).
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim::test {

inline std::string g1SceneXml() { return std::string(MMMSIM_SHARED_DIR) + "/data/robots/unitree_g1/scene.xml"; }

/// G1 from models/robots/g1.json and the shared scene.xml, compiled once.
inline std::shared_ptr<const validate::Robot> g1Robot() {
  static const std::shared_ptr<const validate::Robot> robot =
      validate::robotFromDefinition(*models::builtinRobotDefinition("g1"), g1SceneXml());
  return robot;
}

/// Column of a joint in the G1 layout.
inline int g1Column(const std::string& joint) {
  const int c = g1Robot()->layout->componentIndex(joint);
  if (c < 0) throw std::invalid_argument("G1 has no joint " + joint);
  return c;
}

/// The keyframe `home` as one layout row (mm, rad).
inline Eigen::VectorXd g1HomeRow() {
  const mjModel* m = g1Robot()->model.get();
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  if (key < 0) throw std::runtime_error("scene.xml has no keyframe home");
  const LayoutPtr& layout = g1Robot()->layout;
  Eigen::VectorXd row(layout->dof());
  for (int i = 0; i < layout->dof(); ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, layout->componentName(i).c_str());
    const double v = m->key_qpos[key * m->nq + m->jnt_qposadr[j]];
    row[i] = layout->componentKind(i) == JointKind::Translation ? v * 1000.0 : v;
  }
  return row;
}

/// Standing at `home` for `seconds` at `rate_hz`, both shoulders pitching and the elbows bending
/// a little (amplitudes 0.1–0.2 rad, 0.3–0.6 Hz, phases from `seed`): every check passes.
inline Motion g1CleanMotion(unsigned seed, double rate_hz = 100, double seconds = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> amp(0.1, 0.2), freq(0.3, 0.6), phase(0, 2 * M_PI);
  const int frames = static_cast<int>(std::lround(seconds * rate_hz));
  Motion motion(g1Robot()->layout, frames);
  const Eigen::VectorXd home = g1HomeRow();
  struct Wave { int column; double a, f, p; };
  std::vector<Wave> waves;
  for (const char* j : {"left_shoulder_pitch_joint", "right_shoulder_pitch_joint", "left_elbow_joint", "right_elbow_joint"})
    waves.push_back({g1Column(j), amp(rng), freq(rng), phase(rng)});
  for (int k = 0; k < frames; ++k) {
    const double t_s = k / rate_hz;
    motion.timestamps_ms[static_cast<size_t>(k)] = t_s * 1000.0;
    Eigen::VectorXd row = home;
    for (const Wave& w : waves) row[w.column] += w.a * std::sin(2 * M_PI * w.f * t_s + w.p) * (1 - std::exp(-t_s));
    motion.frames.row(k) = row.transpose();
  }
  return motion;
}

/// Moves the site `site` of a G1 foot by `delta_world_m` (world frame) without turning it, by
/// Newton steps on the six joints of that leg (`side` "left"/"right"); the rest of the row is
/// kept. Throws when it does not converge to 1e-9 m / 1e-9 rad.
inline Eigen::VectorXd g1MoveFoot(const Eigen::VectorXd& row, const std::string& side, const Eigen::Vector3d& delta_world_m) {
  const validate::Robot& r = *g1Robot();
  const mjModel* m = r.model.get();
  sim::Data data(r.model);
  mjData* d = data.get();
  const LayoutPtr& layout = r.layout;
  auto toQpos = [&](const Eigen::VectorXd& v) {
    for (int i = 0; i < layout->dof(); ++i) {
      const int j = mj_name2id(m, mjOBJ_JOINT, layout->componentName(i).c_str());
      d->qpos[m->jnt_qposadr[j]] = layout->componentKind(i) == JointKind::Translation ? v[i] / 1000.0 : v[i];
    }
    data.kinematics();
  };
  const int site = mj_name2id(m, mjOBJ_SITE, (side + "_foot").c_str());
  std::vector<int> columns, dofs;
  for (const char* j : {"_hip_pitch_joint", "_hip_roll_joint", "_hip_yaw_joint", "_knee_joint", "_ankle_pitch_joint", "_ankle_roll_joint"}) {
    columns.push_back(g1Column(side + j));
    dofs.push_back(m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, (side + j).c_str())]);
  }
  toQpos(row);
  using RowMat = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const Eigen::Vector3d p_target = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site) + delta_world_m;
  const Eigen::Matrix3d R_target = Eigen::Map<const RowMat>(d->site_xmat + 9 * site);
  Eigen::VectorXd v = row;
  for (int it = 0; it < 50; ++it) {
    toQpos(v);
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
    const Eigen::Matrix3d R = Eigen::Map<const RowMat>(d->site_xmat + 9 * site);
    const Eigen::AngleAxisd err_r(R_target * R.transpose());
    Eigen::Matrix<double, 6, 1> e;
    e << p_target - p, err_r.angle() * err_r.axis();
    if (e.norm() < 1e-9) return v;
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
    mj_jacSite(m, d, jp.data(), jr.data(), site);
    Eigen::Matrix<double, 6, 6> J;
    for (int c = 0; c < 6; ++c) J.col(c) << jp.col(dofs[c]), jr.col(dofs[c]);
    const Eigen::Matrix<double, 6, 1> dq = J.fullPivLu().solve(e);
    for (int c = 0; c < 6; ++c) v[columns[c]] += dq[c];
  }
  throw std::runtime_error("g1MoveFoot: the leg IK did not converge");
}

}  // namespace mmmsim::test
