#include "mmmsim/validate/dynamics_track.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/validate/nnls.hpp"
#include "mmmsim/validate/support_polygon.hpp"

namespace mmmsim::validate {
namespace {

using Eigen::Map;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using RowMat = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
using JacMat = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

/// q̇ and q̈ at frame k from the quadratic through frames a < b < c around it (k = b inside the
/// trajectory, k = a at the first frame, k = c at the last). False when a step is ≤ 0 or not finite.
bool derivatives(const Trajectory& t, int k, Eigen::VectorXd& qvel, Eigen::VectorXd& qacc) {
  const int n = t.frameCount(), joints = t.jointCount();
  qvel.setZero(joints);
  qacc.setZero(joints);
  if (!t.q.row(k).allFinite()) return false;
  if (n == 1) return true;  // one pose: at rest
  const auto time_s = [&](int i) { return t.timestamps_ms[static_cast<size_t>(i)] * 1e-3; };
  if (n == 2) {
    const double h = time_s(1) - time_s(0);
    if (!(h > 0) || !t.q.allFinite()) return false;
    qvel = (t.q.row(1) - t.q.row(0)).transpose() / h;
    return true;
  }
  const int a = std::clamp(k - 1, 0, n - 3), b = a + 1, c = a + 2;
  const double h1 = time_s(b) - time_s(a), h2 = time_s(c) - time_s(b);
  if (!(h1 > 0 && h2 > 0) || !t.q.row(a).allFinite() || !t.q.row(b).allFinite() || !t.q.row(c).allFinite()) return false;
  // Newton form q(τ) = q_a + d1 (τ − t_a) + d2 (τ − t_a)(τ − t_b).
  const Eigen::VectorXd d1 = (t.q.row(b) - t.q.row(a)).transpose() / h1;
  const Eigen::VectorXd d2 = ((t.q.row(c) - t.q.row(b)).transpose() / h2 - d1) / (h1 + h2);
  const double at = k == a ? -h1 : (k == b ? h1 : h1 + 2 * h2);  // 2τ − t_a − t_b
  qvel = d1 + d2 * at;
  qacc = 2 * d2;
  return true;
}

/// Friction coefficient between a foot geom and the floor: their explicit <pair>'s when there is
/// one, else the larger sliding friction of the two (MuJoCo's default combination).
double frictionWithFloor(const mjModel& m, int geom, int floor) {
  for (int p = 0; p < m.npair; ++p)
    if ((m.pair_geom1[p] == geom && m.pair_geom2[p] == floor) || (m.pair_geom1[p] == floor && m.pair_geom2[p] == geom))
      return m.pair_friction[5 * p];
  return std::max(m.geom_friction[3 * geom], m.geom_friction[3 * floor]);
}

struct ContactPoint {
  Vector3d p_world_m;
  int body;
  double mu;
};

}  // namespace

DynamicsTrack trackDynamics(const mjModel& model, const Trajectory& t, const Limits& limits, const GroundSetup* ground) {
  // No constraint forces (contacts, joint limits, friction loss): qfrc_inverse is then the force
  // the motion needs, and mj_inverse skips collision detection.
  sim::ModelCopy copy(model, "the checked model", [](mjModel& m) { m.opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_CONTACT; });
  const mjModel* m = copy.model();
  mjData* d = copy.data();
  const int frames = t.frameCount(), joints = t.jointCount(), nv = m->nv;
  std::vector<int> dof(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j) dof[static_cast<size_t>(j)] = m->jnt_dofadr[t.joints[static_cast<size_t>(j)].joint_id];

  // The floating base: its six joints' dofs, in the layout's order.
  std::vector<int> base_joint;
  if (ground) {
    for (const std::string& name : models::floatingBaseColumns()) {
      const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (j >= 0) base_joint.push_back(j);
    }
    if (base_joint.size() != 6) base_joint.clear();
  }

  DynamicsTrack tr;
  tr.computed.assign(static_cast<size_t>(frames), 0);
  tr.tau.setConstant(frames, joints, NAN);
  tr.peak_torque_ratio.setConstant(frames, NAN);
  tr.peak_torque_joint.setConstant(frames, -1);
  tr.legged = !base_joint.empty();
  if (tr.legged) {
    tr.mass_kg = mj_getTotalmass(m);
    tr.weight_N = tr.mass_kg * Map<const Vector3d>(m->opt.gravity).norm();
    tr.F_floor_N.setConstant(frames, 3, NAN);
    tr.M_floor_Nm.setConstant(frames, 3, NAN);
    tr.p_floor_com_m.setConstant(frames, 3, NAN);
    tr.p_floor_cop_m.setConstant(frames, 2, NAN);
    tr.support_polygon_m.assign(static_cast<size_t>(frames), {});
    tr.cop_inside_m.setConstant(frames, NAN);
    tr.friction.setConstant(frames, NAN);
    tr.residual_force_N.setConstant(frames, NAN);
    tr.stance_feet.setZero(frames);
  }
  const double contact_height_m = ground ? ground->thresholds.stance_height_mm * 1e-3 : 0;
  const int floor = ground ? ground->floor_geom : -1;

  Eigen::VectorXd qvel, qacc, tau(nv);
  JacMat jac(3, nv);
  std::vector<ContactPoint> points, foot;  // reused: no allocation per frame once they have grown
  std::vector<Vector3d> candidates;
  std::vector<Vector2d> flat;
  Eigen::MatrixXd A, G;
  for (int k = 0; k < frames; ++k) {
    if (!derivatives(t, k, qvel, qacc)) continue;
    tr.computed[static_cast<size_t>(k)] = 1;
    mju_copy(d->qpos, m->qpos0, m->nq);
    mju_zero(d->qvel, nv);
    mju_zero(d->qacc, nv);
    for (int j = 0; j < joints; ++j) {
      d->qpos[t.joints[static_cast<size_t>(j)].qpos_adr] = t.q(k, j);
      d->qvel[dof[static_cast<size_t>(j)]] = qvel[j];
      d->qacc[dof[static_cast<size_t>(j)]] = qacc[j];
    }
    mj_inverse(m, d);
    tau = Map<const Eigen::VectorXd>(d->qfrc_inverse, nv);

    if (tr.legged) {
      const Matrix3d R_world_floor = Map<const RowMat>(d->geom_xmat + 9 * floor);
      const Vector3d p_world_floor = Map<const Vector3d>(d->geom_xpos + 3 * floor);
      const Vector3d n = R_world_floor.col(2);
      // Contact points: per foot, its geoms' footprint points near the floor, reduced to the corners
      // of their hull in the floor plane (points inside it add no new wrench).
      points.clear();
      for (size_t f = 0; f < ground->feet.size(); ++f) {
        foot.clear();
        for (int g : ground->feet[f].geoms) {
          candidates.clear();
          footprintCandidates_world_m(*m, *d, g, floor, candidates);
          const double mu = frictionWithFloor(*m, g, floor);
          for (const Vector3d& p : candidates)
            if ((p - p_world_floor).dot(n) <= contact_height_m) foot.push_back({p, m->geom_bodyid[g], mu});
        }
        if (foot.empty()) continue;
        tr.stance_feet[k] |= 1 << f;
        flat.clear();
        for (const ContactPoint& c : foot) flat.push_back((R_world_floor.transpose() * (c.p_world_m - p_world_floor)).head<2>());
        for (int i : convexHull(flat)) points.push_back(foot[static_cast<size_t>(i)]);
      }
      // The base rows: slide j gives axis_j · F, hinge j gives axis_j · (M − anchor_j × F) for a
      // wrench (F, M about the world origin); H maps the wrench to them.
      Eigen::Matrix<double, 6, 6> H;
      Eigen::Matrix<double, 6, 1> b;
      for (int r = 0; r < 6; ++r) {
        const int j = base_joint[static_cast<size_t>(r)];
        const Vector3d axis = Map<const Vector3d>(d->xaxis + 3 * j), anchor = Map<const Vector3d>(d->xanchor + 3 * j);
        if (m->jnt_type[j] == mjJNT_SLIDE) H.row(r) << axis.transpose(), 0, 0, 0;
        else H.row(r) << -axis.cross(anchor).transpose(), axis.transpose();
        b[r] = tau[m->jnt_dofadr[j]];
      }
      const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(H);
      const Eigen::Matrix<double, 6, 1> wrench = lu.isInvertible() ? Eigen::Matrix<double, 6, 1>(lu.solve(b))
                                                                   : Eigen::Matrix<double, 6, 1>::Constant(NAN);
      const Vector3d F_world = wrench.head<3>(), M_world = wrench.tail<3>();
      const Vector3d F_floor = R_world_floor.transpose() * F_world;
      const Vector3d M_floor = R_world_floor.transpose() * (M_world - p_world_floor.cross(F_world));
      tr.F_floor_N.row(k) = F_floor.transpose();
      tr.M_floor_Nm.row(k) = M_floor.transpose();
      tr.p_floor_com_m.row(k) = (R_world_floor.transpose() * (Map<const Vector3d>(d->subtree_com) - p_world_floor)).transpose();
      if (F_floor.z() > 0) tr.p_floor_cop_m.row(k) << -M_floor.y() / F_floor.z(), M_floor.x() / F_floor.z();

      if (!points.empty()) {
        std::vector<Vector2d>& polygon = tr.support_polygon_m[static_cast<size_t>(k)];
        flat.clear();
        double mu_min = INFINITY;
        for (const ContactPoint& c : points) {
          flat.push_back((R_world_floor.transpose() * (c.p_world_m - p_world_floor)).head<2>());
          mu_min = std::min(mu_min, c.mu);
        }
        for (int i : convexHull(flat)) polygon.push_back(flat[static_cast<size_t>(i)]);
        tr.friction[k] = mu_min;
        if (tr.p_floor_cop_m.row(k).allFinite()) tr.cop_inside_m[k] = signedDistanceInside(polygon, tr.p_floor_cop_m.row(k).transpose());
        // Distribute: f_i = Σ_e λ_ie (n + μ_i t_e), λ ≥ 0; columns = the base rows of J_iᵀ (n + μ_i t_e).
        const Vector3d tx = R_world_floor.col(0), ty = R_world_floor.col(1);
        const int np = static_cast<int>(points.size());
        A.resize(6, 4 * np);
        G.resize(nv, 4 * np);
        for (int i = 0; i < np; ++i) {
          const ContactPoint& c = points[static_cast<size_t>(i)];
          mj_jac(m, d, jac.data(), nullptr, c.p_world_m.data(), c.body);
          const Vector3d edges[4] = {n + c.mu * tx, n - c.mu * tx, n + c.mu * ty, n - c.mu * ty};
          for (int e = 0; e < 4; ++e) {
            G.col(4 * i + e) = jac.transpose() * edges[e];
            for (int r = 0; r < 6; ++r) A(r, 4 * i + e) = G(m->jnt_dofadr[base_joint[static_cast<size_t>(r)]], 4 * i + e);
          }
        }
        // A ridge of 1e-6 of the mean column norm²: far below the fit's scale (it moves the
        // wrench by ~1e-6 relative), enough to pick the evenly spread distribution.
        const double ridge = 1e-6 * A.colwise().squaredNorm().mean();
        const NnlsResult fit = nonNegativeLeastSquares(A, b, ridge);
        tau -= G * fit.x;
        Eigen::Matrix<double, 6, 1> residual_rows;
        for (int r = 0; r < 6; ++r) residual_rows[r] = tau[m->jnt_dofadr[base_joint[static_cast<size_t>(r)]]];
        tr.residual_force_N[k] = lu.isInvertible() ? Eigen::Matrix<double, 6, 1>(lu.solve(residual_rows)).head<3>().norm() : NAN;
      } else {
        tr.residual_force_N[k] = F_world.norm();
      }
    }

    double peak = 0;
    int peak_joint = -1;
    for (int j = 0; j < joints; ++j) {
      tr.tau(k, j) = tau[dof[static_cast<size_t>(j)]];
      const double limit = limits.joint[static_cast<size_t>(j)].torque;
      if (!std::isfinite(limit) || !(limit > 0)) continue;
      const double ratio = std::abs(tr.tau(k, j)) / limit;
      if (ratio > peak || peak_joint < 0) peak = ratio, peak_joint = j;
    }
    tr.peak_torque_ratio[k] = peak;
    tr.peak_torque_joint[k] = peak_joint;
  }
  return tr;
}

DynamicsPeaks dynamicsPeaks(const DynamicsTrack& tr, const Limits& limits) {
  DynamicsPeaks p;
  const int frames = static_cast<int>(tr.computed.size()), joints = static_cast<int>(tr.tau.cols());
  p.peak_torque_ratio_per_joint.assign(static_cast<size_t>(joints), NAN);
  for (int k = 0; k < frames; ++k) {
    if (!tr.computed[static_cast<size_t>(k)]) continue;
    ++p.frames_computed;
    for (int j = 0; j < joints; ++j) {
      const double limit = limits.joint[static_cast<size_t>(j)].torque;
      if (!std::isfinite(limit) || !(limit > 0)) continue;
      const double ratio = std::abs(tr.tau(k, j)) / limit;
      double& peak = p.peak_torque_ratio_per_joint[static_cast<size_t>(j)];
      if (!(ratio <= peak)) peak = ratio;
      if (!(ratio <= p.peak_torque_ratio)) p.peak_torque_ratio = ratio, p.peak_torque_joint = j, p.peak_torque_frame = k;
    }
    if (tr.legged && std::isfinite(tr.cop_inside_m[k]) && !(tr.cop_inside_m[k] >= p.min_cop_inside_m))
      p.min_cop_inside_m = tr.cop_inside_m[k], p.min_cop_inside_frame = k;
  }
  return p;
}

const DynamicsTrack& dynamicsTrackOf(const CheckInput& in, std::optional<DynamicsTrack>& own) {
  if (in.dynamics_track) return *in.dynamics_track;
  return own.emplace(trackDynamics(*in.model, *in.trajectory, *in.limits, in.ground));
}

}  // namespace mmmsim::validate
