// Works out the MMM ↔ ARMAR-III frame correspondence from the ARMAR-III description, once.
// Every rule is stated where it is applied; README.md tabulates the result.
#include "mmmsim/converters/armar_correspondence.hpp"

#include <cmath>
#include <stdexcept>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/robot_profile.hpp"

namespace mmmsim::converters {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kStructureTolerance = 1e-9;  // axes must be perpendicular/parallel to this

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("ARMAR-III correspondence: " + what); }

// Access to the description by body name, with the zero-pose world frames.
struct Armar {
  const models::ModelDescription& d;
  std::vector<models::Pose> zero;

  explicit Armar(const models::ModelDescription& desc) : d(desc), zero(models::forwardKinematics(desc, Eigen::VectorXd::Zero(desc.dof()))) {}

  int body(const std::string& name) const {
    const int b = d.bodyIndex(name);
    if (b < 0) fail("no body '" + name + "'");
    return b;
  }
  const models::BodyDesc& desc(const std::string& name) const { return d.body(body(name)); }
  void requireParent(const std::string& child, const std::string& parent) const {
    if (desc(child).parent != body(parent)) fail("body '" + child + "' is not a child of '" + parent + "'");
  }
  /// Body frame in its parent frame (the joints at zero).
  Matrix3d Q(const std::string& name) const { return desc(name).quat.toRotationMatrix(); }
  Matrix3d R0(const std::string& name) const { return zero[static_cast<size_t>(body(name))].R; }
  Vector3d p0_mm(const std::string& name) const { return zero[static_cast<size_t>(body(name))].p_m * 1000.0; }
  /// The body's single hinge: axis in the body frame.
  Vector3d hingeAxis(const std::string& name) const {
    const models::BodyDesc& b = desc(name);
    if (b.joints.size() != 1 || b.joints[0].type != models::JointType::Hinge) fail("body '" + name + "' must have exactly one hinge");
    return b.joints[0].axis.normalized();
  }
  Vector3d axisWorld0(const std::string& name) const { return R0(name) * hingeAxis(name); }
  int qIndex(const std::string& joint) const {
    const int q = d.jointIndex(joint);
    if (q < 0) fail("no joint '" + joint + "'");
    return q;
  }
};

// Sign (±1) of the component of `v` along the unit vector `u`, which must be ±1 to the tolerance.
double alignedSign(const Vector3d& v, const Vector3d& u, const std::string& what) {
  const double c = v.dot(u);
  if (std::abs(std::abs(c) - 1.0) > kStructureTolerance) fail(what + " (|cos| = " + std::to_string(std::abs(c)) + ")");
  return c > 0 ? 1.0 : -1.0;
}

// A right-handed frame from its x and z axes (world), which must be perpendicular.
Matrix3d frameFromXZ(const Vector3d& x, const Vector3d& z, const std::string& what) {
  if (std::abs(x.dot(z)) > kStructureTolerance) fail(what + ": x and z axes are not perpendicular");
  Matrix3d R;
  R.col(2) = z.normalized();
  R.col(0) = (x - x.dot(R.col(2)) * R.col(2)).normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  return R;
}

// A fixed rotation D that must be Rx(δ)·R_k(ε) (k = z or y): returns (δ, ε).
Eigen::Vector2d splitXThen(const Matrix3d& D, int k, const std::string& what) {
  const Vector3d e_k = Vector3d::Unit(k);
  // Rx(δ)·R_k(ε) keeps the k axis in the plane ⊥ x: x·(D e_k) = 0.
  if (std::abs(D.col(k).x()) > kStructureTolerance) fail(what + ": offset is not x-then-" + std::string(1, "xyz"[k]));
  const Vector3d dk = D.col(k);
  // Rx(δ)·e_k: for k = z → (0, −sδ, cδ); for k = y → (0, cδ, sδ).
  const double delta = k == 2 ? std::atan2(-dk.y(), dk.z()) : std::atan2(dk.z(), dk.y());
  const Matrix3d rest = Eigen::AngleAxisd(-delta, Vector3d::UnitX()).toRotationMatrix() * D;  // = R_k(ε)
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  const double eps = std::atan2(rest(k2, k1), rest(k1, k1));
  (void)e_k;
  return {delta, eps};
}

AngleRange rangeOf(const models::JointDesc& j) {
  if (j.type == models::JointType::Hinge && j.limited) return {j.range_lo, j.range_hi};
  return {};
}


/// The description's joints must be armar3Layout()'s, in its order.
void checkJointOrder(const models::ModelDescription& d) {
  const JointLayout& layout = *models::armar3Layout();
  if (d.dof() != layout.dof()) fail("the description has " + std::to_string(d.dof()) + " joints, armar3Layout() " + std::to_string(layout.dof()));
  for (int i = 0; i < layout.dof(); ++i)
    if (d.jointNames()[static_cast<size_t>(i)] != layout.componentName(i)) fail("joint order differs from armar3Layout() at " + layout.componentName(i));
}

/// The platform: x/y slides along world x/y, yaw about world z, then the hip.
struct PlatformPart {
  int x = -1, y = -1, yaw = -1;
  Eigen::Vector2d hip_offset_xy_mm;
  SegmentCorrespondence segment;
};

PlatformPart platformPart(const Armar& A) {
  const models::BodyDesc& p = A.desc("Platform");
  if (p.parent != -1 || p.joints.size() != 3 || !p.quat.toRotationMatrix().isIdentity(1e-12)) fail("Platform must be a world body with 3 joints");
  if (p.joints[0].type != models::JointType::Slide || !p.joints[0].axis.isApprox(Vector3d::UnitX()) ||
      p.joints[1].type != models::JointType::Slide || !p.joints[1].axis.isApprox(Vector3d::UnitY()) ||
      p.joints[2].type != models::JointType::Hinge || !p.joints[2].axis.isApprox(Vector3d::UnitZ()))
    fail("Platform joints must be slide x, slide y, hinge z");
  PlatformPart out;
  out.x = A.qIndex(p.joints[0].name);
  out.y = A.qIndex(p.joints[1].name);
  out.yaw = A.qIndex(p.joints[2].name);
  A.requireParent("Hip_Pitch", "Platform");
  out.hip_offset_xy_mm = (A.desc("Hip_Pitch").pos * 1000.0).head<2>();
  out.segment = {"root", "root", "Platform", A.R0("Platform").transpose(),
                 "the platform stays level: only the root's heading corresponds (its tilt goes to the hip)", false};
  return out;
}

/// The hip: R_platform_torso(q)·C_torso = R_P·R_VT6 (root tilt merged in by f2).
ArmarGroup hipGroup(const Armar& A, const Matrix3d& C_torso) {
  A.requireParent("Hip_Roll", "Hip_Pitch");
  A.requireParent("Hip_Yaw", "Hip_Roll");
  return {"hip",
          ThreeAxisChain(A.Q("Hip_Pitch"), A.hingeAxis("Hip_Pitch"), A.Q("Hip_Roll"), A.hingeAxis("Hip_Roll"), A.Q("Hip_Yaw"),
                         A.hingeAxis("Hip_Yaw"), C_torso),
          {A.qIndex("Hip_Pitch"), A.qIndex("Hip_Roll"), A.qIndex("Hip_Yaw")},
          {}};
}

/// The neck: Neck 1–3 meet in one point; Head_Tilt 120 mm higher. Redundancy rule: Head_Tilt
/// carries the skullbase flexion (SB α), the three lower joints the rest, so that
/// C_torsoᵀ·R_torso_neck3·(Q_tilt·C_head) = R_VC7 ∘ R_SB ∘ Rx(α_SB)ᵀ.
struct NeckPart {
  ArmarGroup group;
  AngleMap head_tilt;
  Matrix3d Q_neck3_tilt;
  Vector3d tilt_axis;
  SegmentCorrespondence segment;
};

NeckPart neckPart(const Armar& A, const Matrix3d& C_torso, const Matrix3d& C_head, const JointLayout& mmm) {
  A.requireParent("Head_Base", "Hip_Yaw");
  A.requireParent("Neck_1_Pitch", "Head_Base");
  A.requireParent("Neck_2_Roll", "Neck_1_Pitch");
  A.requireParent("Neck_3_Yaw", "Neck_2_Roll");
  A.requireParent("Head_Tilt", "Neck_3_Yaw");
  NeckPart out;
  out.Q_neck3_tilt = A.Q("Head_Tilt");
  out.tilt_axis = A.hingeAxis("Head_Tilt");
  out.group = {"neck",
               ThreeAxisChain(C_torso.transpose() * A.Q("Head_Base") * A.Q("Neck_1_Pitch"), A.hingeAxis("Neck_1_Pitch"), A.Q("Neck_2_Roll"),
                              A.hingeAxis("Neck_2_Roll"), A.Q("Neck_3_Yaw"), A.hingeAxis("Neck_3_Yaw"), out.Q_neck3_tilt * C_head),
               {A.qIndex("Neck_1_Pitch"), A.qIndex("Neck_2_Roll"), A.qIndex("Neck_3_Yaw")},
               {}};
  // Rot(tilt axis, t)·C_head = C_head·Rx(σ·t): the tilt axis must be the head's x axis.
  out.head_tilt = {A.qIndex("Head_Tilt"), mmm.at("SB").offset + 0,
                   alignedSign(C_head.transpose() * out.tilt_axis, Vector3d::UnitX(), "Head_Tilt axis is not the head's x axis"), 0.0};
  out.segment = {"neck", "BLN", "Neck_3_Yaw", out.Q_neck3_tilt * C_head,
                 "neck link at zero tilt = head frame (exact only when SB is a pure flexion)", false};
  return out;
}

/// One arm: the shoulder group, the elbow and wrist angle maps and the upper arm, forearm and
/// hand segments (in that order).
struct ArmPart {
  ArmarGroup shoulder;
  std::array<AngleMap, 2> elbow, wrist;
  std::array<SegmentCorrespondence, 3> segments;
};

ArmPart armPart(const Armar& A, const Matrix3d& C_torso, int side, const JointLayout& mmm) {
  const std::string S = side == 0 ? "L" : "R";
  const std::string s1 = "Shoulder_1_" + S, s2 = "Shoulder_2_" + S, ua = "Upperarm_" + S, el = "Elbow_" + S, fa = "Underarm_" + S,
                    w1 = "Wrist_1_" + S, w2 = "Wrist_2_" + S, hand = "Hand_" + S;
  A.requireParent(s1, "Hip_Yaw");
  A.requireParent(s2, s1);
  A.requireParent(ua, s2);
  A.requireParent(el, ua);
  A.requireParent(fa, el);
  A.requireParent(w1, fa);
  A.requireParent(w2, w1);
  A.requireParent(hand, w2);
  // Upper arm: z = upper-arm roll axis pointing from the elbow to the shoulder; x = elbow axis,
  // the sign that points to the subject's right (MMM x is world +x on both sides).
  Vector3d z_ua = A.axisWorld0(ua);
  if (z_ua.dot(A.p0_mm(el) - A.p0_mm(ua)) > 0) z_ua = -z_ua;
  Vector3d x_ua = A.axisWorld0(el);
  if (x_ua.x() < 0) x_ua = -x_ua;
  const Matrix3d R_world_ua0 = frameFromXZ(x_ua, z_ua, ua);
  const Matrix3d C_ua = A.R0(ua).transpose() * R_world_ua0;

  // Forearm: z = forearm roll axis pointing from the wrist to the elbow; x = Wrist 1 axis with
  // the sign given by the palm: the MMM palm faces +x of the hand (left) / −x (right) and the
  // MMM hand frame equals the forearm frame at zero wrist; Simox hands grasp towards −x of the
  // hand frame (GCP, TCP Precision and TCP Power all lie at negative x).
  Vector3d z_fa = A.axisWorld0(fa);
  if (z_fa.dot(A.p0_mm(w1) - A.p0_mm(fa)) > 0) z_fa = -z_fa;
  const Vector3d palm_world0 = -A.R0(hand).col(0);
  const Vector3d x_hint = side == 0 ? palm_world0 : Vector3d(-palm_world0);
  Vector3d x_fa = A.axisWorld0(w1);
  if (std::abs(x_fa.dot(x_hint)) < 0.5) fail(S + " wrist: Wrist 1 axis is not along the palm normal at the zero pose");
  if (x_fa.dot(x_hint) < 0) x_fa = -x_fa;
  const Matrix3d R_world_fa0 = frameFromXZ(x_fa, z_fa, fa);
  const Matrix3d C_fa = A.R0(fa).transpose() * R_world_fa0;

  // Hand: ARMAR's zero wrist is the MMM's zero wrist (hand straight along the forearm).
  const Matrix3d C_hand = A.R0(hand).transpose() * R_world_fa0;

  const std::string s = side == 0 ? "_l" : "_r";
  const std::string M = side == 0 ? "L" : "R";
  ArmPart out;
  out.segments = {SegmentCorrespondence{"upperarm" + s, M + "S", ua, C_ua,
                                        "x = elbow axis (towards +x), z = upper-arm roll axis (towards the shoulder)"},
                  SegmentCorrespondence{"forearm" + s, M + "E", fa, C_fa,
                                        "x = Wrist 1 axis (palm side), z = forearm roll axis (towards the elbow)"},
                  SegmentCorrespondence{"hand" + s, M + "W", hand, C_hand,
                                        "zero wrist ↔ zero wrist: hand frame = forearm frame at q_wrist = 0"}};

  // Shoulder: C_torsoᵀ·R_torso_ua(q)·C_ua = R_SC·R_S (the seed's merge of SC and S).
  out.shoulder = {"shoulder" + s,
                  ThreeAxisChain(C_torso.transpose() * A.Q(s1), A.hingeAxis(s1), A.Q(s2), A.hingeAxis(s2), A.Q(ua), A.hingeAxis(ua), C_ua),
                  {A.qIndex(s1), A.qIndex(s2), A.qIndex(ua)},
                  {}};

  // Elbow: C_uaᵀ·Q_el·Rot(a_el, qE)·Q_fa·Rot(a_fa, qU)·C_fa = Rx(σ1·qE)·D·Rz(σ2·qU), D = Rx(δ)·Rz(ε).
  {
    const double s_e = alignedSign(C_ua.transpose() * A.Q(el) * A.hingeAxis(el), Vector3d::UnitX(), el + " axis is not the upper arm's x");
    const double s_u = alignedSign(C_fa.transpose() * A.hingeAxis(fa), Vector3d::UnitZ(), fa + " axis is not the forearm's z");
    const Eigen::Vector2d off = splitXThen(C_ua.transpose() * A.Q(el) * A.Q(fa) * C_fa, 2, M + " elbow");
    const int le = mmm.at(M + "E").offset;
    out.elbow = {AngleMap{A.qIndex(el), le + 0, s_e, off[0]}, AngleMap{A.qIndex(fa), le + 1, s_u, off[1]}};
  }
  // Wrist: C_faᵀ·Q_w1·Rot(a_w1, q6)·Q_w2·Rot(a_w2, q7)·Q_hand·C_hand = Rx(σ3·q6)·D'·Ry(σ4·q7).
  {
    const double s_1 = alignedSign(C_fa.transpose() * A.Q(w1) * A.hingeAxis(w1), Vector3d::UnitX(), w1 + " axis is not the forearm's x");
    const double s_2 = alignedSign((A.Q(hand) * C_hand).transpose() * A.hingeAxis(w2), Vector3d::UnitY(), w2 + " axis is not the hand's y");
    const Eigen::Vector2d off = splitXThen(C_fa.transpose() * A.Q(w1) * A.Q(w2) * A.Q(hand) * C_hand, 1, M + " wrist");
    const int lw = mmm.at(M + "W").offset;
    out.wrist = {AngleMap{A.qIndex(w1), lw + 0, s_1, off[0]}, AngleMap{A.qIndex(w2), lw + 1, s_2, off[1]}};
  }
  return out;
}
}  // namespace

ArmarCorrespondence::ArmarCorrespondence(const models::ModelDescription& d) {
  checkJointOrder(d);
  for (int i = 0; i < d.dof(); ++i) ranges_.push_back(rangeOf(d.joint(i)));
  const Armar A(d);
  const JointLayout& mmm = *mmmLayout();

  // Rigid segments with the same zero posture: the MMM frame is the link's zero-pose world frame.
  const Matrix3d C_torso = A.R0("Hip_Yaw").transpose();
  C_head_ = A.R0("Head_Tilt").transpose();
  segments_.push_back({"torso", "BT", "Hip_Yaw", C_torso, "same zero posture: MMM torso frame = torso link's zero-pose world frame"});
  segments_.push_back({"head", "BUN", "Head_Tilt", C_head_, "same zero posture: MMM head frame = head link's zero-pose world frame"});

  const PlatformPart platform = platformPart(A);
  platform_x_ = platform.x;
  platform_y_ = platform.y;
  platform_yaw_ = platform.yaw;
  hip_offset_xy_mm_ = platform.hip_offset_xy_mm;
  segments_.push_back(platform.segment);

  hip_ = hipGroup(A, C_torso);

  const NeckPart neck = neckPart(A, C_torso, C_head_, mmm);
  neck_ = neck.group;
  head_tilt_ = neck.head_tilt;
  Q_neck3_tilt_ = neck.Q_neck3_tilt;
  tilt_axis_ = neck.tilt_axis;
  segments_.push_back(neck.segment);

  for (int side = 0; side < 2; ++side) {
    const ArmPart arm = armPart(A, C_torso, side, mmm);
    segments_.insert(segments_.end(), arm.segments.begin(), arm.segments.end());
    shoulder_[side] = arm.shoulder;
    elbow_[side] = arm.elbow;
    wrist_[side] = arm.wrist;
  }

  // Every joint is driven by exactly one rule, except the eyes.
  std::vector<int> driven(static_cast<size_t>(d.dof()), 0);
  auto drive = [&](int q) { ++driven[static_cast<size_t>(q)]; };
  for (int q : {platform_x_, platform_y_, platform_yaw_, head_tilt_.armar_index}) drive(q);
  for (const ArmarGroup* g : {&hip_, &neck_, &shoulder_[0], &shoulder_[1]})
    for (int q : g->armar_index) drive(q);
  for (int side = 0; side < 2; ++side)
    for (const auto* maps : {&elbow_[side], &wrist_[side]})
      for (const AngleMap& m : *maps) drive(m.armar_index);
  for (int q = 0; q < d.dof(); ++q) {
    if (driven[static_cast<size_t>(q)] > 1) fail("joint " + models::armar3Layout()->componentName(q) + " is driven twice");
    if (driven[static_cast<size_t>(q)] == 0) undriven_.push_back(q);
  }
  for (ArmarGroup* g : {&hip_, &neck_, &shoulder_[0], &shoulder_[1]})
    for (int k = 0; k < 3; ++k) g->ranges[static_cast<size_t>(k)] = ranges_[static_cast<size_t>(g->armar_index[static_cast<size_t>(k)])];
}

const SegmentCorrespondence& ArmarCorrespondence::segment(const std::string& name) const {
  for (const SegmentCorrespondence& s : segments_)
    if (s.segment == name) return s;
  throw std::invalid_argument("no segment correspondence '" + name + "'");
}

std::shared_ptr<const ArmarCorrespondence> kinematicArmarCorrespondence(const std::string& profile_path) {
  models::Armar3Params params;
  params.allowed_collisions = false;  // kinematics only
  models::ModelDescription d = models::buildArmar3(params);
  if (!profile_path.empty()) d = models::RobotProfile::load(profile_path).apply(d, models::armar3JointAliases());
  return std::make_shared<const ArmarCorrespondence>(d);
}

}  // namespace mmmsim::converters
