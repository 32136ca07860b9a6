// ARMAR-III from the Simox model (kinematics_facts §1). Link frames: every joint body has its
// origin on the joint axis and turns about its local z (DH joints) or about the Simox axis
// (hip, eye tilt, eye pans); frames follow the classic DH convention of the Simox files,
// T = RotZ(θ + q)·TransZ(d)·TransX(a)·RotX(α), with the body frame = parent DH frame·RotZ(θ).
#include "mmmsim/models/armar3_model.hpp"

#include <map>

#include "builder_util.hpp"

namespace mmmsim::models {

namespace {

using detail::deg;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector4d;

const Vector4d kGrey{0.72, 0.74, 0.78, 1.0};
const Vector4d kDark{0.35, 0.37, 0.42, 1.0};
const Vector4d kBlue{0.25, 0.42, 0.70, 1.0};
const Vector4d kHand{0.80, 0.80, 0.75, 1.0};
const Vector4d kTcp{1.0, 0.6, 0.0, 1.0};

Isometry3d dh(double theta_deg, double d_mm, double a_mm, double alpha_deg) {
  Isometry3d T = Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(deg(theta_deg), Vector3d::UnitZ()));
  T.translate(Vector3d(0, 0, d_mm * 1e-3));
  T.translate(Vector3d(a_mm * 1e-3, 0, 0));
  T.rotate(Eigen::AngleAxisd(deg(alpha_deg), Vector3d::UnitX()));
  return T;
}
Isometry3d rotZ(double theta_deg) {
  Isometry3d T = Isometry3d::Identity();
  T.rotate(Eigen::AngleAxisd(deg(theta_deg), Vector3d::UnitZ()));
  return T;
}
Isometry3d trans(double x_mm, double y_mm, double z_mm) {
  Isometry3d T = Isometry3d::Identity();
  T.translate(Vector3d(x_mm, y_mm, z_mm) * 1e-3);
  return T;
}

// Builds the tree in world coordinates of the zero pose, then stores bodies relative to their
// parents. `frame` is the running (classic DH) frame of the chain being built.
struct Builder {
  std::vector<BodyDesc> bodies;
  std::vector<Isometry3d> world;  // zero-pose world frame of each body
  const RobotProfile* profile = nullptr;  // velocity / acceleration limits

  int add(const std::string& simox_name, int parent, const Isometry3d& X_world_body) {
    BodyDesc b;
    b.name = mjcfSafeName(simox_name);
    b.parent = parent;
    const Isometry3d X_parent_body = parent < 0 ? X_world_body : world[static_cast<size_t>(parent)].inverse() * X_world_body;
    b.pos = detail::snap(Vector3d(X_parent_body.translation()));
    b.quat = detail::snap(quatFromMatrix(X_parent_body.linear()));
    bodies.push_back(std::move(b));
    world.push_back(X_world_body);
    return static_cast<int>(bodies.size()) - 1;
  }
  BodyDesc& at(int i) { return bodies[static_cast<size_t>(i)]; }

  void joint(int body, const std::string& simox_name, const Vector3d& axis, double lo_deg, double hi_deg) {
    JointDesc j = detail::hinge(mjcfSafeName(simox_name), axis, deg(lo_deg), deg(hi_deg));
    profileLimits(j, simox_name);
    at(body).joints.push_back(j);
  }

  /// The joint's velocity and acceleration limits from the robot profile (0 where it gives none).
  void profileLimits(JointDesc& j, const std::string& simox_name) const {
    const JointLimits l = profile->limitsFor(mjcfSafeName(simox_name), simox_name);
    j.velocity_limit = l.velocity_limit.value_or(0.0);
    j.acceleration_limit = l.acceleration_limit.value_or(0.0);
  }

  // A box given as world extents at the zero pose (mm, from the convex hulls §1.9).
  void worldBox(int body, const std::string& name, const Vector3d& lo_mm, const Vector3d& hi_mm, const Vector4d& rgba,
                GeomRole role = GeomRole::Collision) {
    const Isometry3d X_body_world = world[static_cast<size_t>(body)].inverse();
    const Vector3d centre_world = 0.5 * (lo_mm + hi_mm) * 1e-3;
    GeomDesc g = detail::box(name, detail::snap(Vector3d(X_body_world * centre_world)), detail::snap(Vector3d(0.5 * (hi_mm - lo_mm) * 1e-3)),
                             rgba, detail::snap(quatFromMatrix(X_body_world.linear())));
    g.role = role;
    at(body).geoms.push_back(g);
  }
  // Mass with the centre of mass at a world point of the zero pose and the inertia of a solid
  // box of the given world extents (an estimate: Simox gives masses, not inertias).
  void massWorldBox(int body, double kg, const Vector3d& lo_mm, const Vector3d& hi_mm) {
    BodyDesc& b = at(body);
    const Isometry3d X_body_world = world[static_cast<size_t>(body)].inverse();
    b.mass = kg;
    b.com = detail::snap(Vector3d(X_body_world * (0.5 * (lo_mm + hi_mm) * 1e-3)));
    // Principal axes are taken along the body axes; the box is world-aligned, so use the
    // world extents permuted into body axes (exact for the world-aligned links).
    const Matrix3d R = X_body_world.linear();
    const Vector3d edges_world = (hi_mm - lo_mm) * 1e-3;
    const Vector3d edges_body = (R.cwiseAbs() * edges_world);
    b.inertia = detail::boxInertia(kg, edges_body);
  }
  void massAtJoint(int body, double kg, double radius_m) {
    BodyDesc& b = at(body);
    b.mass = kg;
    b.com = Vector3d::Zero();
    b.inertia = Vector3d::Constant(0.4 * kg * radius_m * radius_m);
  }
};

struct ArmJoint {
  const char* name_l;
  const char* name_r;
  double theta_l, theta_r, d_l, d_r, a, alpha;
  double lo_l, hi_l, lo_r, hi_r;
  double mass;  // kg; 0 = none in Simox
};

// kinematics_facts §1.4 (one-line DH of the Simox arm files).
const ArmJoint kArm[7] = {
    {"Shoulder 1 L", "Shoulder 1 R", 90, 90, 0, 0, 0, 90, -106.91, 80, -106.94, 80, 3.65},
    {"Shoulder 2 L", "Shoulder 2 R", 75, 105, 0, 0, 0, 90, -94.62, 13.85, -13.85, 94.62, 2.5},
    {"Upperarm L", "Upperarm R", -90, -90, -310, -310, 20, 90, -69.65, 108.25, -108.11, 73.94, 1.55685},
    {"Elbow L", "Elbow R", 90, 90, -7.5, 7.5, 0, -90, -122.96, 55, -114.58, 55, 1.15744},
    {"Underarm L", "Underarm R", 90, 90, -240, -240, 0, -90, -108.25, 69.65, -69.65, 108.25, 2.26566087},
    {"Wrist 1 L", "Wrist 1 R", -90, -90, 0, 0, 0, -90, -29.36, 24.11, -29.18, 29.88, 1.29945309},
    {"Wrist 2 L", "Wrist 2 R", -90, -90, 0, 0, 0, 90, -38.4, 44.32, -30.9, 50.87, 0.0},
};

// Placeholder mass for links Simox gives none (eye tilt, eye pans, Wrist 2) [kg].
constexpr double kPlaceholderMass = 0.05;

}  // namespace

std::string mjcfSafeName(const std::string& name) {
  std::string s = name;
  for (char& c : s)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) c = '_';
  return s;
}

const std::vector<std::string>& armar3SimoxJointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"X_Platform", "Y_Platform", "Yaw_Platform", "Hip Pitch", "Hip Roll", "Hip Yaw",
                                  "Neck_1_Pitch", "Neck_2_Roll", "Neck_3_Yaw", "Head_Tilt", "Cameras", "Eye_Left", "Eye_Right"};
    for (const ArmJoint& j : kArm) n.push_back(j.name_l);
    for (const ArmJoint& j : kArm) n.push_back(j.name_r);
    return n;
  }();
  return names;
}

const std::map<std::string, std::string>& armar3JointAliases() {
  static const std::map<std::string, std::string> aliases = [] {
    std::map<std::string, std::string> a;
    for (const std::string& n : armar3SimoxJointNames()) a[n] = mjcfSafeName(n);
    return a;
  }();
  return aliases;
}

const std::map<std::string, std::string>& armar3SimoxNameOfJoint() {
  static const std::map<std::string, std::string> names = [] {
    std::map<std::string, std::string> m;
    for (const auto& [simox, mjcf] : armar3JointAliases()) m[mjcf] = simox;
    return m;
  }();
  return names;
}

const LayoutPtr& armar3Layout() {
  static const LayoutPtr layout = [] {
    std::vector<std::string> names;
    std::vector<JointKind> kinds;
    for (const std::string& n : armar3SimoxJointNames()) {
      names.push_back(mjcfSafeName(n));
      kinds.push_back(n == "X_Platform" || n == "Y_Platform" ? JointKind::Translation : JointKind::Rotation);
    }
    return hingeLayout("armar3", names, kinds);
  }();
  return layout;
}

namespace {

const Vector3d kX = Vector3d::UnitX(), kY = Vector3d::UnitY(), kZ = Vector3d::UnitZ();

/// The platform body with its x / y slides and yaw; returns the body.
int addPlatform(Builder& b) {
  // Platform: holonomic base, x and y slides along the world axes (Simox _withPlatformJoints:
  // X_Platform and Y_Platform, net direction world +x / +y) and yaw about z. The slides are
  // unlimited here: Simox's 0..5000 / 0..10000 mm are workspace bounds of one file variant.
  const int platform = b.add("Platform", -1, Isometry3d::Identity());
  {
    JointDesc x = detail::freeSlide("X_Platform", kX), y = detail::freeSlide("Y_Platform", kY);
    b.profileLimits(x, "X_Platform");
    b.profileLimits(y, "Y_Platform");
    b.at(platform).joints = {x, y};
    b.joint(platform, "Yaw_Platform", kZ, -360, 360);
  }
  b.at(platform).mass = 100.0;
  b.at(platform).com = Vector3d(0, 0, 0.2);
  b.at(platform).inertia = detail::boxInertia(100.0, Vector3d(0.677, 0.682, 0.954));
  b.worldBox(platform, "Platform_col", {-336, -333, 0}, {341, 349, 954}, kDark);

  return platform;
}

/// Hip pitch → roll → yaw, the last carrying the torso; returns the torso body.
int addHip(Builder& b, int platform, const Isometry3d& X_hip) {
  // Three axes meeting at X_hip = (0, 158, 890) mm, pitch (x) → roll (y) → yaw (z).
  const int hip_pitch = b.add("Hip Pitch", platform, X_hip);
  b.joint(hip_pitch, "Hip Pitch", kX, -45, 45);
  b.massWorldBox(hip_pitch, 10.0, {-228, 87, 845}, {187, 221, 976});
  b.worldBox(hip_pitch, "Hip_Pitch_col", {-228, 87, 845}, {187, 221, 976}, kGrey);
  const int hip_roll = b.add("Hip Roll", hip_pitch, X_hip);
  b.joint(hip_roll, "Hip Roll", kY, -45, 45);
  b.massWorldBox(hip_roll, 10.0, {-119, 27, 824}, {126, 228, 1018});
  b.worldBox(hip_roll, "Hip_Roll_col", {-119, 27, 824}, {126, 228, 1018}, kGrey);
  const int torso = b.add("Hip Yaw", hip_roll, X_hip);
  b.joint(torso, "Hip Yaw", kZ, -45, 45);
  b.massWorldBox(torso, 15.415, {-181, -41, 911}, {181, 254, 1522});
  b.worldBox(torso, "Hip_Yaw_col", {-181, -41, 911}, {181, 254, 1522}, kBlue);
  b.at(torso).sites.push_back(detail::site("Center_of_Arms", Vector3d(0, -0.035, 0.485), SiteKind::Other, 0.01, kTcp));

  return torso;
}

/// Head Base, the three neck joints, the head and the two eye cameras.
void addHead(Builder& b, int torso, const Isometry3d& X_center_of_arms, const Armar3Params& params) {
  // Head: Head Base (fixed, 4 kg) → neck pitch, roll, yaw (one point) → upper pitch 120 mm higher.
  const Isometry3d X_head_trafo = X_center_of_arms * trans(0, 0, 118);
  const int head_base = b.add("Head Base", torso, X_head_trafo);
  b.massWorldBox(head_base, 4.0, {-42, 59, 1428}, {44, 188, 1506});
  b.worldBox(head_base, "Head_Base_col", {-42, 59, 1428}, {44, 188, 1506}, kGrey);
  Isometry3d F = X_head_trafo * dh(90, 0, 0, 90);  // Head Base DH frame
  const int neck1 = b.add("Neck_1_Pitch", head_base, F * rotZ(90));
  b.joint(neck1, "Neck_1_Pitch", kZ, -45, 45);
  b.massAtJoint(neck1, 4.0, 0.04);
  // Neck links (hulls 42 × 50 × 163, 70 × 106 × 79, 115 × 32 × 98 mm; their placement is not in
  // the facts): the pitch and roll housings as spheres on the neck pivot, the yaw link as a
  // capsule along the yaw axis, so that the neck's own rotations do not sweep box corners.
  b.at(neck1).geoms.push_back(detail::sphere("Neck_1_Pitch_col", Vector3d::Zero(), 0.025, kDark));
  F = b.world.back() * dh(0, 0, 0, 90);
  const int neck2 = b.add("Neck_2_Roll", neck1, F * rotZ(90));
  b.joint(neck2, "Neck_2_Roll", kZ, -45, 45);
  b.massAtJoint(neck2, 2.0, 0.04);
  b.at(neck2).geoms.push_back(detail::sphere("Neck_2_Roll_col", Vector3d::Zero(), 0.035, kDark));
  F = b.world.back() * dh(0, 0, 0, 90);
  const int neck3 = b.add("Neck_3_Yaw", neck2, F * rotZ(90));
  b.joint(neck3, "Neck_3_Yaw", kZ, -45, 45);
  b.massAtJoint(neck3, 2.0, 0.04);
  b.at(neck3).geoms.push_back(detail::capsule("Neck_3_Yaw_col", Vector3d(0, 0, 0.045), Vector3d(0, 0, 0.100), 0.020, kDark));
  F = b.world.back() * dh(0, 120, 0, 90);
  const int head = b.add("Head_Tilt", neck3, F * rotZ(0));
  b.joint(head, "Head_Tilt", kZ, -45, 45);
  b.massWorldBox(head, 6.79877, {-118, 80, 1550}, {118, 263, 1787});
  // Head: the ellipsoid inscribed in the hull box (236 × 183 × 237 mm); the box's corners would
  // reach into the torso box at 13° of neck roll.
  b.worldBox(head, "Head_Tilt_col", {-118, 80, 1550}, {118, 263, 1787}, kGrey);
  b.at(head).geoms.back().type = GeomType::Ellipsoid;
  b.at(head).sites.push_back(detail::site("Head_Top", detail::snap(Vector3d(b.world.back().inverse() * Vector3d(0, 0.1715, 1.787))), SiteKind::Scoring, 0.01, kTcp));
  F = b.world.back() * dh(0, 0, 0, -90) * dh(0, 54.5, 0, -90);  // Head_Tilt DH, then Head Center
  // Common eye tilt: 100 mm in front of Head Center, about its z.
  const int cameras = b.add("Cameras", head, F * trans(100, 0, 0));
  b.joint(cameras, "Cameras", kZ, -30, 45);
  b.massAtJoint(cameras, kPlaceholderMass, 0.02);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const Isometry3d X_eye = b.world[static_cast<size_t>(cameras)] * dh(0, left ? 46.5 : -46.5, 0, -90);
    const int eye = b.add(left ? "Eye_Left" : "Eye_Right", cameras, X_eye);
    b.joint(eye, left ? "Eye_Left" : "Eye_Right", kZ, -30, 30);
    b.massAtJoint(eye, kPlaceholderMass, 0.02);
    GeomDesc ball = detail::sphere("", Vector3d(0.005, 0, 0), 0.02, Vector4d(0.95, 0.95, 0.95, 1));
    ball.role = GeomRole::Visual;
    b.at(eye).geoms.push_back(ball);
    // Simox camera frame: 20 mm along the eye's x, then RPY (0, 90°, 0): z forward, x up, y right.
    // MuJoCo cameras look along −z with +y up: R_eye_mjcam = R_eye_simoxcam · P.
    const Isometry3d X_eye_simoxcam = trans(20, 0, 0) * Isometry3d(Eigen::AngleAxisd(deg(90), kY));
    Matrix3d P;
    P << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    CameraDesc cam;
    cam.name = left ? "EyeLeftCamera" : "EyeRightCamera";
    cam.pos = detail::snap(Vector3d(X_eye_simoxcam.translation()));
    cam.quat = detail::snap(quatFromMatrix(X_eye_simoxcam.linear() * P));
    cam.fovy_deg = params.fovy_deg;
    cam.width_px = params.image_width_px;
    cam.height_px = params.image_height_px;
    b.at(eye).cameras.push_back(cam);
  }

}

/// A world box given for the left side (mm); the right side's is its mirror image in x.
std::pair<Vector3d, Vector3d> sideBox(bool left, const Vector3d& lo_left, const Vector3d& hi_left) {
  if (left) return {lo_left, hi_left};
  return {Vector3d(-hi_left.x(), lo_left.y(), lo_left.z()), Vector3d(-lo_left.x(), hi_left.y(), hi_left.z())};
}

/// The hand of one side: a fixed body at the wrist with palm, fingers, thumb and tool sites.
void addHand(Builder& b, int w2, const Isometry3d& X_world_wrist2, bool left) {
  const std::string S = left ? "L" : "R";
  // Hand: fixed body at the wrist, frame = the Wrist 2 DH frame: z along the hand (forward at
  // q = 0), −x to the palm's upper side, −y (left hand) / +y (right) towards the fingers' side.
  // This places Palm 1 and the TCP where kinematics_facts §1.6 has them; the EndArm row's extra
  // α = 90° is not applied (with it the TCP would point sideways).
  const Isometry3d X_hand = X_world_wrist2;
  const int hand = b.add("Hand " + S, w2, X_hand);
  b.at(hand).mass = 6.6;  // palm 1 + palm 2 (0.8 kg each) + 10 phalanges (0.5 kg each)
  b.at(hand).com = Vector3d(0, 0, 0.07);
  b.at(hand).inertia = detail::boxInertia(6.6, Vector3d(0.065, 0.092, 0.17));
  auto [p_lo, p_hi] = sideBox(left, {-338, 406, 1064}, {-247, 453, 1129});
  b.worldBox(hand, "Hand_" + S + "_palm_col", p_lo, p_hi, kHand);
  // Fingers at zero angles (straight): index..pinky off Palm 2 at hand (−8.7, ±13.5, 65.25) mm,
  // spread over 73 mm in y, proximal 40.2 + distal 61 mm long; the thumb points along −x.
  const double sy = left ? -1.0 : 1.0;  // Simox: L uses −, R uses + in hand y for the fingers
  b.at(hand).geoms.push_back(detail::box("Hand_" + S + "_fingers_col", Vector3d(-8.7, sy * 23.0, 138.5) * 1e-3,
                                         Vector3d(10, 46.5, 68.5) * 1e-3, kHand));
  b.at(hand).geoms.push_back(detail::capsule("Hand_" + S + "_thumb_col", Vector3d(-0.040, 0, 0.065), Vector3d(-0.140, 0, 0.065), 0.010, kHand));
  const Eigen::Quaterniond pitch(Eigen::AngleAxisd(deg(-45), kY));
  auto tool = [&](const std::string& name, const Vector3d& p_mm, const Eigen::Quaterniond& q) {
    SiteDesc s = detail::site(mjcfSafeName(name), p_mm * 1e-3, SiteKind::Tool, 0.008, kTcp);
    s.quat = q;
    b.at(hand).sites.push_back(s);
  };
  tool("TCP " + S, {0, 0, 130}, Eigen::Quaterniond::Identity());
  tool("GCP " + S, {-40, 20 * sy, 90}, pitch);
  tool("TCP Precision " + S, {-84, 0, 144}, pitch);
  tool("TCP Power " + S, {-50, 16 * sy, 115}, pitch);
}

/// One arm (left or right): TrafoToLeftArm / TrafoToRightArm ∓232 mm in x from Center of Arms,
/// arm base DH (θ −90, α 90), then the 7 joints with their masses and collision geoms, then the
/// hand (addHand) at the frame after Wrist 2.
void addArm(Builder& b, int torso, const Isometry3d& X_center_of_arms, bool left) {
  const std::string S = left ? "L" : "R";
  Isometry3d Fa = X_center_of_arms * trans(left ? -232 : 232, 0, 0) * dh(-90, 0, 0, 90);
  int parent = torso;
  for (int k = 0; k < 7; ++k) {
    const ArmJoint& j = kArm[k];
    const double theta = left ? j.theta_l : j.theta_r;
    const int body = b.add(left ? j.name_l : j.name_r, parent, Fa * rotZ(theta));
    b.joint(body, left ? j.name_l : j.name_r, kZ, left ? j.lo_l : j.lo_r, left ? j.hi_l : j.hi_r);
    Fa = b.world.back() * dh(0, left ? j.d_l : j.d_r, j.a, j.alpha);
    parent = body;
  }
  const int s1 = parent - 6, s2 = parent - 5, ua = parent - 4, el = parent - 3, fa = parent - 2, w1 = parent - 1, w2 = parent;
  auto side_box = [left](const Vector3d& lo_left, const Vector3d& hi_left) { return sideBox(left, lo_left, hi_left); };
  auto [s1_lo, s1_hi] = side_box({-266, 36, 1313}, {-122, 211, 1458});
  b.massWorldBox(s1, kArm[0].mass, s1_lo, s1_hi);
  b.worldBox(s1, b.at(s1).name + "_col", s1_lo, s1_hi, kGrey);
  auto [s2_lo, s2_hi] = side_box({-290, 73, 1295}, {-182, 175, 1406});
  b.massWorldBox(s2, kArm[1].mass, s2_lo, s2_hi);
  // Shoulder 2 (hull 102 × 106 × 102 mm around the shoulder point): a sphere of the hull's
  // half-size centred on the point where the three shoulder axes meet, so that turning the
  // shoulder does not sweep box corners into the torso 1 mm away.
  b.at(s2).geoms.push_back(detail::sphere(b.at(s2).name + "_col", Vector3d::Zero(), 0.048, kGrey));
  // Upper arm and forearm: capsules along the limb (local z), from the hull's local extents.
  b.at(ua).geoms.push_back(detail::capsule(b.at(ua).name + "_col", Vector3d(0, 0, -0.062), Vector3d(0, 0, -0.280), 0.041, kBlue));
  b.at(ua).mass = kArm[2].mass;
  b.at(ua).com = Vector3d(0, 0, -0.171);
  b.at(ua).inertia = detail::segmentInertia(kArm[2].mass, 0.300, 0.041, 2);
  auto [el_lo, el_hi] = side_box({-362, 116, 1040}, {-277, 191, 1114});
  b.massAtJoint(el, kArm[3].mass, 0.035);  // Simox: CoM at the joint
  b.worldBox(el, b.at(el).name + "_col", el_lo, el_hi, kGrey);
  b.at(fa).geoms.push_back(detail::capsule(b.at(fa).name + "_col", Vector3d(0, 0, -0.093), Vector3d(0, 0, -0.203), 0.047, kBlue));
  b.at(fa).mass = kArm[4].mass;
  b.at(fa).com = Vector3d(0, 0, -0.148);
  b.at(fa).inertia = detail::segmentInertia(kArm[4].mass, 0.204, 0.047, 2);
  auto [w1_lo, w1_hi] = side_box({-348, 371, 1045}, {-291, 395, 1111});
  b.massWorldBox(w1, kArm[5].mass, w1_lo, w1_hi);
  b.worldBox(w1, b.at(w1).name + "_col", w1_lo, w1_hi, kGrey);
  b.massAtJoint(w2, kPlaceholderMass, 0.02);

  addHand(b, w2, Fa, left);
}

}  // namespace

ModelDescription buildArmar3(const Armar3Params& params) {
  Builder b;
  b.profile = params.profile ? params.profile : &armar3DefaultProfile();
  const int platform = addPlatform(b);
  const Isometry3d X_hip = trans(0, 158, 890);
  const int torso = addHip(b, platform, X_hip);
  const Isometry3d X_center_of_arms = X_hip * trans(0, -35, 485);
  addHead(b, torso, X_center_of_arms, params);
  for (int side = 0; side < 2; ++side) addArm(b, torso, X_center_of_arms, side == 0);

  ModelSpec spec;
  spec.name = "armar3";
  spec.comment = "ARMAR-III after the Simox model (mmmsim). World: x = robot's right, y = forward, z = up. "
                 "Joint bodies have their origin on the joint axis; DH joints turn about local z.";
  spec.bodies = std::move(b.bodies);
  ModelDescription description(std::move(spec));
  return params.allowed_collisions ? withAllowedCollisions(description, params.acm) : description;
}

}  // namespace mmmsim::models
