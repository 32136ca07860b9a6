// Pure-Eigen forward kinematics of a description vs MuJoCo's body poses (issue 7 acceptance:
// 10⁴ random MMM configurations, 1e-9 m and 1e-9 rad), and the MMM's X'Z'Y' convention.
#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <sstream>

#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Angle of R_aᵀ·R_b, accurate near zero (2·atan2 on the quaternion, unlike acos of the trace).
double angleBetween(const Matrix3d& R_a, const Matrix3d& R_b) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(R_a.transpose() * R_b)).angle();
}

// Random configuration: limited joints uniform in their range, others in ±π (hinges) / ±2 m.
Eigen::VectorXd randomQpos(const models::ModelDescription& d, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd q(d.dof());
  for (int i = 0; i < d.dof(); ++i) {
    const models::JointDesc& j = d.joint(i);
    double lo = -M_PI, hi = M_PI;
    if (j.limited) {
      lo = j.range_lo;
      hi = j.range_hi;
    } else if (j.type == models::JointType::Slide) {
      lo = -2.0;
      hi = 2.0;
    }
    q[i] = lo + (hi - lo) * u(rng);
  }
  return q;
}

struct Worst {
  double position_m = 0, rotation_rad = 0;
};

Worst compare(const models::ModelDescription& d, int samples, std::uint64_t seed) {
  const sim::Model m = sim::Model::fromDescription(d);
  sim::Data data(m);
  std::mt19937_64 rng(seed);
  std::vector<models::Pose> poses;
  Worst w;
  for (int s = 0; s < samples; ++s) {
    const Eigen::VectorXd q = randomQpos(d, rng);
    data.setQpos(q.data());
    models::forwardKinematics(d, q, poses);
    for (int b = 0; b < d.bodyCount(); ++b) {
      const int id = b + 1;  // description body b is MuJoCo body b + 1
      const Vector3d p = Eigen::Map<const Vector3d>(data->xpos + 3 * id);
      const Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data->xmat + 9 * id);
      w.position_m = std::max(w.position_m, (p - poses[static_cast<size_t>(b)].p_m).norm());
      w.rotation_rad = std::max(w.rotation_rad, angleBetween(R, poses[static_cast<size_t>(b)].R));
    }
  }
  return w;
}

models::ModelDescription bareMmm() {
  models::MmmParams p;
  p.allowed_collisions = false;
  return models::buildMmm(p);
}

}  // namespace

TEST(ForwardKinematics, BodyOrderIsMuJoCosBodyOrder) {
  const models::ModelDescription d = bareMmm();
  const sim::Model m = sim::Model::fromDescription(d);
  ASSERT_EQ(m->nbody, d.bodyCount() + 1);
  for (int b = 0; b < d.bodyCount(); ++b) EXPECT_EQ(m.bodyId(d.body(b).name), b + 1);
  for (int i = 0; i < d.dof(); ++i) EXPECT_EQ(m->jnt_qposadr[m.requireJoint(d.joint(i).name)], i);
}

TEST(ForwardKinematics, MmmAgreesWithMuJoCoOn10000RandomConfigurations) {
  const Worst w = compare(bareMmm(), 10000, 1);
  std::ostringstream numbers;
  numbers << "max position error " << w.position_m << " m, max rotation error " << w.rotation_rad << " rad";
  RecordProperty("fk_agreement", numbers.str());
  std::cout << numbers.str() << "\n";
  EXPECT_LT(w.position_m, 1e-9);
  EXPECT_LT(w.rotation_rad, 1e-9);
}

TEST(ForwardKinematics, Armar3AndHmcAgreeWithMuJoCo) {
  models::Armar3Params ap;
  ap.allowed_collisions = false;
  models::HmcParams hp;
  hp.allowed_collisions = false;
  for (const models::ModelDescription& d : {models::buildArmar3(ap), models::buildHmc(hp)}) {
    const Worst w = compare(d, 2000, 2);
    EXPECT_LT(w.position_m, 1e-9) << d.name();
    EXPECT_LT(w.rotation_rad, 1e-9) << d.name();
  }
}

TEST(ForwardKinematics, EveryMmmBallJointIsRXZY) {
  // Independent of the generic FK: the rotation of each MMM body relative to its parent equals
  // core's R_X'Z'Y'(α, β, γ) of the joint's angles (missing angles 0), as SPEC §1 demands.
  const models::ModelDescription d = bareMmm();
  const sim::Model m = sim::Model::fromDescription(d);
  sim::Data data(m);
  std::mt19937_64 rng(3);
  double worst = 0;
  for (int s = 0; s < 2000; ++s) {
    const Eigen::VectorXd q = randomQpos(d, rng);
    data.setQpos(q.data());
    for (const JointSpec& joint : mmmLayout()->joints()) {
      if (joint.kind != JointKind::Rotation) continue;
      Vector3d angles = Vector3d::Zero();
      int c = 0;
      for (int k = 0; k < 3; ++k)
        if (joint.free[static_cast<size_t>(k)]) angles[k] = q[d.jointIndex(joint.components[static_cast<size_t>(c++)])];
      const int body = m->jnt_bodyid[m.requireJoint(joint.components[0])];
      const int parent = m->body_parentid[body];
      using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
      const Matrix3d R_world_body = Eigen::Map<const RowMajor3>(data->xmat + 9 * body);
      const Matrix3d R_world_parent = Eigen::Map<const RowMajor3>(data->xmat + 9 * parent);
      worst = std::max(worst, angleBetween(R_world_parent.transpose() * R_world_body, composeEuler(kXZY, angles)));
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(ForwardKinematics, WrongSizeThrows) {
  const models::ModelDescription d = bareMmm();
  EXPECT_THROW(models::forwardKinematics(d, Eigen::VectorXd::Zero(51)), std::invalid_argument);
}
