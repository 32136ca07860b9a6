// f2 (MMM → ARMAR-III, whole body), its inverse, the frame correspondence and explicit clamping.
// Segment orientations are checked with the pure-Eigen forward kinematics of both descriptions
// (test_score checks the same in MuJoCo).
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "retarget_fixtures.hpp"

using namespace mmmsim;
using namespace mmmsim::converters;

namespace {

constexpr double kDeg = M_PI / 180.0;

using test::kinematicArmar3;
using test::kinematicMmm;

struct Fixture {
  models::ModelDescription armar = kinematicArmar3();
  models::ModelDescription mmm = kinematicMmm();
  std::shared_ptr<const ArmarCorrespondence> corr = std::make_shared<const ArmarCorrespondence>(armar);
  MmmToArmar f2{corr};
  ArmarToMmm inverse{corr, mmm};
  std::vector<int> mmm_qpos;  // layout index → description qpos index
  Fixture() {
    for (int i = 0; i < mmmLayout()->dof(); ++i) mmm_qpos.push_back(mmm.jointIndex(mmmLayout()->componentName(i)));
  }
  // World rotations of every body of each model (layout vectors in mm / rad).
  std::vector<models::Pose> mmmPoses(const double* q) const {
    Eigen::VectorXd qpos = Eigen::VectorXd::Zero(mmm.dof());
    for (int i = 0; i < mmmLayout()->dof(); ++i)
      qpos[mmm_qpos[static_cast<size_t>(i)]] = q[i] * (mmmLayout()->componentKind(i) == JointKind::Translation ? 1e-3 : 1.0);
    return models::forwardKinematics(mmm, qpos);
  }
  std::vector<models::Pose> armarPoses(const double* q) const {
    Eigen::VectorXd qpos(kArmarDof);
    for (int i = 0; i < kArmarDof; ++i) qpos[i] = q[i] * (models::armar3Layout()->componentKind(i) == JointKind::Translation ? 1e-3 : 1.0);
    return models::forwardKinematics(armar, qpos);
  }
  // Largest orientation difference over the exactly corresponding segments [rad] (with
  // `all`, also over the root and neck).
  double worstSegmentError(const double* mmm_q, const double* armar_q, bool all = false) const {
    const auto pm = mmmPoses(mmm_q), pa = armarPoses(armar_q);
    double worst = 0;
    for (const SegmentCorrespondence& s : corr->segments()) {
      if (!s.exact && !all) continue;
      const Eigen::Matrix3d R_m = pm[static_cast<size_t>(mmm.bodyIndex(s.mmm_body))].R;
      const Eigen::Matrix3d R_a = pa[static_cast<size_t>(armar.bodyIndex(s.armar_body))].R * s.R_link_segment;
      worst = std::max(worst, rotationDistance(R_m, R_a));
    }
    return worst;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

Eigen::Matrix<double, kArmarDof, 1> randomArmar(std::mt19937_64& rng, const ArmarCorrespondence& c) {
  Eigen::Matrix<double, kArmarDof, 1> q = test::randomInLimitArmar(rng, c);
  q[c.platformYaw()] = M_PI * (2 * std::uniform_real_distribution<double>(0.0, 1.0)(rng) - 1);  // compared as is: keep it in (−π, π]
  return q;
}

Eigen::Matrix<double, 52, 1> randomMmm(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 52, 1> q;
  for (int i = 0; i < 52; ++i) q[i] = mmmLayout()->componentKind(i) == JointKind::Translation ? 2000 * u(rng) : spread * u(rng);
  return q;
}

// Largest difference over the joints of a mask of groups excluded (angles compared modulo 2π).
double jointGap(const double* a, const double* b, uint32_t skip_mask = 0) {
  double worst = 0;
  for (int i = 0; i < kArmarDof; ++i) {
    if (skip_mask & (1u << i)) continue;
    const bool mm = models::armar3Layout()->componentKind(i) == JointKind::Translation;
    const double d = mm ? std::abs(a[i] - b[i]) * 1e-3 : std::abs(wrapAngle(a[i] - b[i]));
    worst = std::max(worst, d);
  }
  return worst;
}

uint32_t groupMask(const ArmarCorrespondence& c, uint8_t groups) {
  uint32_t m = 0;
  const ArmarGroup* g[kGroupCount] = {&c.hip(), &c.neck(), &c.shoulder(0), &c.shoulder(1)};
  for (int k = 0; k < kGroupCount; ++k)
    if (groups & (1u << k))
      for (int j : g[k]->armar_index) m |= 1u << j;
  return m;
}

}  // namespace

TEST(F2Armar, CorrespondenceIsTheDocumentedOne) {
  const ArmarCorrespondence& c = *fixture().corr;
  // Elbow: α = qE + 90° on both sides (ARMAR's zero has the forearm forward); forearm roll
  // β = qU ± 90° (the zero pose has the palms up); wrist α = ∓q6, γ = ±q7.
  EXPECT_NEAR(c.elbow(0)[0].offset_rad, 90 * kDeg, 1e-12);
  EXPECT_NEAR(c.elbow(1)[0].offset_rad, 90 * kDeg, 1e-12);
  EXPECT_NEAR(c.elbow(0)[1].offset_rad, 90 * kDeg, 1e-12);
  EXPECT_NEAR(c.elbow(1)[1].offset_rad, -90 * kDeg, 1e-12);
  EXPECT_NEAR(c.wrist(0)[0].offset_rad, 0, 1e-12);
  EXPECT_NEAR(c.wrist(0)[1].offset_rad, 0, 1e-12);
  EXPECT_EQ(c.wrist(0)[0].sign, -c.wrist(1)[0].sign);
  EXPECT_EQ(c.headTilt().sign, 1.0);
  EXPECT_TRUE(c.segment("torso").R_link_segment.isIdentity(1e-12));
  EXPECT_EQ(c.segments().size(), 10u);
  int exact = 0;
  for (const SegmentCorrespondence& s : c.segments()) exact += s.exact;
  EXPECT_EQ(exact, 8);  // torso, head, 2 × (upper arm, forearm, hand); not root, neck
  ASSERT_EQ(c.undrivenJoints().size(), 3u);  // the eyes
  EXPECT_EQ(models::armar3Layout()->componentName(c.undrivenJoints()[0]), "Cameras");
  // The upper arm hangs 15° out at ARMAR's zero: MMM upper arm there = 15° abduction.
  const auto pa = fixture().armarPoses(Eigen::Matrix<double, kArmarDof, 1>::Zero().eval().data());
  const auto& ua = c.segment("upperarm_l");
  const Eigen::Matrix3d R = pa[static_cast<size_t>(fixture().armar.bodyIndex(ua.armar_body))].R * ua.R_link_segment;
  EXPECT_NEAR(rotationDistance(R, Eigen::Matrix3d::Identity()), 15 * kDeg, 1e-9);
}

TEST(F2Armar, SegmentOrientationsMatchExactlyForAnyMmmConfiguration) {
  const Fixture& fx = fixture();
  std::mt19937_64 rng(52);
  double worst = 0;
  int marked = 0;
  for (int n = 0; n < 3000; ++n) {
    const auto mmm = randomMmm(rng, 1.2);
    Eigen::Matrix<double, kArmarDof, 1> armar;
    F2Flags flags;
    fx.f2.convert(mmm.data(), armar.data(), flags, nullptr);
    marked += flags.marked();
    worst = std::max(worst, fx.worstSegmentError(mmm.data(), armar.data()));
  }
  std::printf("MMM → ARMAR: worst segment orientation error %.3g rad over 3000 random frames (%d outside limits, unclamped)\n",
              worst, marked);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(marked, 0);
}

TEST(F2Armar, RoundTripArmarMmmArmarRandomConfigurations) {
  const Fixture& fx = fixture();
  std::mt19937_64 rng(3);
  double worst_joint = 0, worst_links = 0;
  int ambiguous = 0;
  for (int n = 0; n < 10000; ++n) {
    const auto q = randomArmar(rng, *fx.corr);
    Eigen::Matrix<double, 52, 1> mmm;
    Eigen::Matrix<double, kArmarDof, 1> back;
    fx.inverse.convert(q.data(), mmm.data(), nullptr);
    F2Flags flags;
    fx.f2.convert(mmm.data(), back.data(), flags, nullptr);
    ASSERT_FALSE(flags.marked()) << "frame " << n;
    const uint32_t skip = groupMask(*fx.corr, flags.ambiguous);
    ambiguous += flags.ambiguous != 0;
    worst_joint = std::max(worst_joint, jointGap(q.data(), back.data(), skip));
    // Where a second solution was taken, the links still coincide.
    // (MMM made from ARMAR: root level and SB a pure flexion, so even root and neck correspond.)
    worst_links = std::max(worst_links, fx.worstSegmentError(mmm.data(), q.data(), true));
    worst_links = std::max(worst_links, fx.worstSegmentError(mmm.data(), back.data(), true));
  }
  std::printf("ARMAR → MMM → ARMAR: worst joint gap %.3g (rad; mm/1000), %d/10000 frames with a second in-limit solution; "
              "worst link orientation gap %.3g rad\n", worst_joint, ambiguous, worst_links);
  EXPECT_LT(worst_joint, 1e-9);
  EXPECT_LT(worst_links, 1e-9);
}

TEST(F2Armar, RoundTripSmoothTrajectoriesKeepsEveryJoint) {
  const Fixture& fx = fixture();
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0;
  for (int traj = 0; traj < 20; ++traj) {
    // Each joint: a sum of two sinusoids inside its range.
    Eigen::Matrix<double, kArmarDof, 4> p;
    for (int i = 0; i < kArmarDof; ++i) p.row(i) << u(rng), u(rng), 0.5 + 3 * u(rng), 0.5 + 3 * u(rng);
    const int frames = 500;
    Motion armar(models::armar3Layout(), frames);
    for (int f = 0; f < frames; ++f) {
      armar.timestamps_ms[static_cast<size_t>(f)] = 10.0 * f;
      const double t = f / 100.0;
      for (int i = 0; i < kArmarDof; ++i) {
        const AngleRange& r = fx.corr->ranges()[static_cast<size_t>(i)];
        const double s = 0.5 + 0.25 * std::sin(p(i, 2) * t + 6 * p(i, 0)) + 0.24 * std::sin(p(i, 3) * t + 6 * p(i, 1));
        armar.frames(f, i) = std::isfinite(r.lo) ? r.lo + (r.hi - r.lo) * s : 3000 * (s - 0.5);
      }
      armar.frames(f, fx.corr->platformYaw()) = 1.9 * M_PI * std::sin(0.3 * t + traj);  // turns beyond ±π
      for (const char* eye : {"Cameras", "Eye_Left", "Eye_Right"}) armar.frames(f, models::armar3Layout()->componentIndex(eye)) = 0;
    }
    std::vector<F2Flags> flags;
    const Motion back = fx.f2.convert(fx.inverse.convert(armar), &flags);
    for (int f = 0; f < frames; ++f) {
      EXPECT_FALSE(flags[static_cast<size_t>(f)].marked());
      for (int i = 0; i < kArmarDof; ++i) {
        const double scale = models::armar3Layout()->componentKind(i) == JointKind::Translation ? 1e-3 : 1.0;
        worst = std::max(worst, std::abs(back.frames(f, i) - armar.frames(f, i)) * scale);
      }
    }
  }
  std::printf("ARMAR → MMM → ARMAR, 20 smooth trajectories × 500 frames: worst joint gap %.3g\n", worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(F2Armar, PicksTheSolutionWithinLimitsThenTheNearerOne) {
  const Fixture& fx = fixture();
  const ArmarGroup& sh = fx.corr->shoulder(0);
  // A shoulder configuration whose second solution is out of limits: f2 must return it.
  std::mt19937_64 rng(21);
  int checked = 0;
  for (int n = 0; n < 2000 && checked < 200; ++n) {
    auto q = randomArmar(rng, *fx.corr);
    Eigen::Matrix<double, 52, 1> mmm;
    fx.inverse.convert(q.data(), mmm.data(), nullptr);
    const ThreeAxisSolutions s = sh.chain.solve(sh.chain.compose(Eigen::Vector3d(q[sh.armar_index[0]], q[sh.armar_index[1]], q[sh.armar_index[2]])));
    Eigen::Matrix<double, kArmarDof, 1> out;
    F2Flags flags;
    fx.f2.convert(mmm.data(), out.data(), flags, nullptr);
    if (flags.ambiguous & (1u << kGroupShoulderL)) {
      // Both in limits: with the other one as the previous frame, continuity takes the other one.
      Eigen::Matrix<double, kArmarDof, 1> prev = out, out2;
      const int other = (std::abs(wrapAngle(s.q[0][0] - out[sh.armar_index[0]])) < 1e-9) ? 1 : 0;
      for (int k = 0; k < 3; ++k) prev[sh.armar_index[static_cast<size_t>(k)]] = s.q[other][k];
      fx.f2.convert(mmm.data(), out2.data(), flags, prev.data());
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(wrapAngle(out2[sh.armar_index[static_cast<size_t>(k)]] - s.q[other][k]), 0, 1e-9);
    } else {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(wrapAngle(out[sh.armar_index[static_cast<size_t>(k)]] - q[sh.armar_index[static_cast<size_t>(k)]]), 0, 1e-9);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 200);
}

TEST(F2Armar, OutOfLimitsIsMarkedNotClampedAndClampingIsExplicit) {
  const Fixture& fx = fixture();
  Eigen::Matrix<double, 52, 1> mmm = Eigen::Matrix<double, 52, 1>::Zero();
  const JointLayout& m = *mmmLayout();
  // Arms 10° out (ARMAR's shoulder 2 cannot bring the upper arm closer than 1.15° to vertical).
  mmm[m.at("LS").offset + 2] = 10 * kDeg;
  mmm[m.at("RS").offset + 2] = -10 * kDeg;
  mmm[m.at("VT6").offset + 1] = 80 * kDeg;  // torso twisted 80°: the hip yaw reaches ±45° only
  mmm[m.at("LE").offset] = 170 * kDeg;      // elbow beyond ARMAR's flexion
  Eigen::Matrix<double, kArmarDof, 1> armar;
  F2Flags flags;
  fx.f2.convert(mmm.data(), armar.data(), flags, nullptr);
  EXPECT_TRUE(flags.marked());
  const int hip_yaw = models::armar3Layout()->componentIndex("Hip_Yaw");
  const int elbow = models::armar3Layout()->componentIndex("Elbow_L");
  EXPECT_TRUE(flags.out_of_limits & (1u << hip_yaw));
  EXPECT_TRUE(flags.out_of_limits & (1u << elbow));
  EXPECT_NEAR(armar[hip_yaw], 80 * kDeg, 1e-12);  // the exact (least-violating) value, not clamped
  EXPECT_NEAR(flags.max_violation_rad, 35 * kDeg, 1e-9);
  EXPECT_LT(fx.worstSegmentError(mmm.data(), armar.data()), 1e-9);
  EXPECT_EQ(flags.clamped, 0u);

  std::vector<Clamp> clamps;
  const int n = clampToRanges(*fx.corr, armar.data(), flags, &clamps);
  EXPECT_EQ(n, 2);
  ASSERT_EQ(clamps.size(), 2u);
  EXPECT_EQ(clamps[0].joint, hip_yaw);
  EXPECT_NEAR(clamps[0].value, 80 * kDeg, 1e-12);
  EXPECT_NEAR(clamps[0].limit, 45 * kDeg, 1e-12);
  EXPECT_NEAR(armar[hip_yaw], 45 * kDeg, 1e-12);
  EXPECT_EQ(flags.clamped, (1u << hip_yaw) | (1u << elbow));
  // After clamping the torso no longer matches (by the 35° clamped), and the segment check shows it.
  const auto pm = fx.mmmPoses(mmm.data()), pa = fx.armarPoses(armar.data());
  const SegmentCorrespondence& torso = fx.corr->segment("torso");
  EXPECT_NEAR(rotationDistance(pm[static_cast<size_t>(fx.mmm.bodyIndex(torso.mmm_body))].R,
                               pa[static_cast<size_t>(fx.armar.bodyIndex(torso.armar_body))].R * torso.R_link_segment),
              35 * kDeg, 1e-9);
}

TEST(F2Armar, PlatformFollowsTheRootOnTheGround) {
  const Fixture& fx = fixture();
  Eigen::Matrix<double, 52, 1> mmm = Eigen::Matrix<double, 52, 1>::Zero();
  const JointLayout& m = *mmmLayout();
  mmm[0] = 1000, mmm[1] = 2000, mmm[2] = 950;
  mmm[m.at("LS").offset + 2] = 10 * kDeg;
  mmm[m.at("RS").offset + 2] = -10 * kDeg;
  mmm[m.at("RT").offset + 1] = 0.5;  // heading
  Eigen::Matrix<double, kArmarDof, 1> armar;
  F2Flags flags;
  fx.f2.convert(mmm.data(), armar.data(), flags, nullptr);
  const auto pa = fx.armarPoses(armar.data());
  const Eigen::Vector3d hip = pa[static_cast<size_t>(fx.armar.bodyIndex("Hip_Pitch"))].p_m * 1000;
  EXPECT_NEAR(hip.x(), 1000, 1e-9);
  EXPECT_NEAR(hip.y(), 2000, 1e-9);
  EXPECT_NEAR(armar[fx.corr->platformYaw()], 0.5, 1e-12);
  for (const char* j : {"Hip_Pitch", "Hip_Roll", "Hip_Yaw"}) EXPECT_NEAR(armar[models::armar3Layout()->componentIndex(j)], 0, 1e-12);
  EXPECT_FALSE(flags.marked());
  // A root leaning forward (no heading change) goes into the hip pitch; the root height is ignored.
  mmm[m.at("RT").offset + 1] = 0;
  mmm[m.at("RT").offset + 0] = 0.2;
  fx.f2.convert(mmm.data(), armar.data(), flags, nullptr);
  EXPECT_NEAR(armar[fx.corr->platformYaw()], 0, 1e-12);
  EXPECT_NEAR(armar[models::armar3Layout()->componentIndex("Hip_Pitch")], 0.2, 1e-12);
  EXPECT_FALSE(flags.marked());
  // An upside-down root (half turn about x) has no heading: previous yaw kept, frame marked.
  mmm[m.at("RT").offset + 0] = M_PI;
  mmm[m.at("RT").offset + 1] = 0;
  Eigen::Matrix<double, kArmarDof, 1> prev = armar;
  prev[fx.corr->platformYaw()] = 0.5;
  fx.f2.convert(mmm.data(), armar.data(), flags, prev.data());
  EXPECT_TRUE(flags.heading_undefined);
  EXPECT_TRUE(flags.marked());
  EXPECT_NEAR(armar[fx.corr->platformYaw()], 0.5, 1e-12);
}

TEST(F2Armar, ArmsHangingStraightDownAreJustOutsideArmarsShoulderRange) {
  const Fixture& fx = fixture();
  const Eigen::Matrix<double, 52, 1> mmm = Eigen::Matrix<double, 52, 1>::Zero();
  Eigen::Matrix<double, kArmarDof, 1> armar;
  F2Flags flags;
  fx.f2.convert(mmm.data(), armar.data(), flags, nullptr);
  const int s2l = models::armar3Layout()->componentIndex("Shoulder_2_L"), s2r = models::armar3Layout()->componentIndex("Shoulder_2_R");
  EXPECT_EQ(flags.out_of_limits, (1u << s2l) | (1u << s2r));
  EXPECT_NEAR(flags.max_violation_rad, (15 - 13.85) * kDeg, 1e-9);
}

TEST(F2Armar, MotionsKeepTimestampsAndRejectOtherLayouts) {
  const Fixture& fx = fixture();
  Motion mmm(mmmLayout(), 3);
  mmm.timestamps_ms = {0, 10, 20};
  const Motion a = fx.f2.convert(mmm);
  EXPECT_EQ(a.layout->name(), "armar3");
  EXPECT_EQ(a.timestamps_ms, mmm.timestamps_ms);
  EXPECT_THROW(fx.f2.convert(a), std::invalid_argument);
  EXPECT_THROW(fx.inverse.convert(mmm), std::invalid_argument);
}

TEST(F2Armar, AVisitorThatClampsDoesNotChangeTheContinuityOfLaterFrames) {
  const Fixture& fx = fixture();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-2.5, 2.5);
  Motion mmm(mmmLayout(), 60);
  for (int i = 0; i < mmm.frameCount(); ++i) {
    mmm.timestamps_ms[static_cast<size_t>(i)] = 10.0 * i;
    for (int c = 0; c < mmm.dof(); ++c)
      if (mmmLayout()->componentKind(c) == JointKind::Rotation) mmm.frames(i, c) = angle(rng);
  }
  std::vector<F2Flags> flags;
  const Motion plain = fx.f2.convert(mmm, &flags);
  int clamped_frames = 0;
  std::vector<int> visited;
  const Motion clamped = fx.f2.convert(mmm, [&](int f, double* row, F2Flags& fl) {
    visited.push_back(f);
    EXPECT_EQ(fl.out_of_limits, flags[static_cast<size_t>(f)].out_of_limits) << f;
    for (int j = 0; j < kArmarDof; ++j) EXPECT_EQ(row[j], plain.frames(f, j)) << f << " " << j;  // unclamped continuity
    if (clampToRanges(fx.f2.correspondence(), row, fl) > 0) ++clamped_frames;
  });
  EXPECT_EQ(static_cast<int>(visited.size()), mmm.frameCount());
  EXPECT_GT(clamped_frames, 0);  // random angles leave the ranges
  for (int i = 0; i < mmm.frameCount(); ++i)
    for (int j = 0; j < kArmarDof; ++j) {
      const AngleRange& r = fx.f2.correspondence().ranges()[static_cast<size_t>(j)];
      EXPECT_LE(rangeViolation(clamped.frames(i, j), r), 0) << i << " " << j;
    }
}
