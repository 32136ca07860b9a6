// The MMM reference model (SPEC §2; kinematics_facts §2.1 lengths, §2.2 limits and masses).
#include "mmmsim/models/mmm_model.hpp"

#include <stdexcept>

#include "builder_util.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/mmm_markers.hpp"

namespace mmmsim::models {

namespace {

using detail::capsule;
using detail::deg;
using detail::hinge;
using detail::segmentInertia;
using detail::site;
using F = MmmSegmentFractions;
using Eigen::Vector3d;
using Eigen::Vector4d;

const Vector3d kX = Vector3d::UnitX(), kY = Vector3d::UnitY(), kZ = Vector3d::UnitZ();
const Vector4d kSkin{0.85, 0.68, 0.55, 1.0};
const Vector4d kTrunk{0.55, 0.62, 0.75, 1.0};
const Vector4d kScoreColour{0.1, 0.8, 0.1, 1.0};

// Limits in degrees as (x lo, x hi, z lo, z hi, y lo, y hi); the joint's components are added
// in Euler order x, z, y for the free ones only.
struct BallLimits {
  double x_lo, x_hi, z_lo, z_hi, y_lo, y_hi;
};

void addBall(BodyDesc& b, const std::string& kit, const BallLimits& l, std::array<bool, 3> free = {true, true, true}) {
  if (free[0]) b.joints.push_back(hinge(kit + "x_joint", kX, deg(l.x_lo), deg(l.x_hi)));
  if (free[1]) b.joints.push_back(hinge(kit + "z_joint", kZ, deg(l.z_lo), deg(l.z_hi)));
  if (free[2]) b.joints.push_back(hinge(kit + "y_joint", kY, deg(l.y_lo), deg(l.y_hi)));
}

struct Builder {
  double H, M;
  std::vector<BodyDesc> bodies;

  int add(const std::string& name, int parent, const Vector3d& pos_fraction) {
    BodyDesc b;
    b.name = name;
    b.parent = parent;
    b.pos = detail::snap(Vector3d(pos_fraction * H));
    bodies.push_back(std::move(b));
    return static_cast<int>(bodies.size()) - 1;
  }
  BodyDesc& at(int i) { return bodies[static_cast<size_t>(i)]; }
  void mass(int i, double fraction, const Vector3d& com_fraction, const Vector3d& inertia) {
    at(i).mass = fraction * M;
    at(i).com = detail::snap(Vector3d(com_fraction * H));
    at(i).inertia = inertia;
  }
  void scoring(int i, const std::string& name, const Vector3d& pos_fraction = Vector3d::Zero()) {
    at(i).sites.push_back(site("score_" + name, detail::snap(Vector3d(pos_fraction * H)), SiteKind::Scoring, 0.008, kScoreColour));
  }
  // Capsule from a to b (fractions of H, body frame), radius r (fraction of H).
  void col(int i, const std::string& name, const Vector3d& a, const Vector3d& b, double r, const Vector4d& rgba = kSkin) {
    at(i).geoms.push_back(capsule(name, detail::snap(Vector3d(a * H)), detail::snap(Vector3d(b * H)), detail::snap(r * H), rgba));
  }
};

}  // namespace

ModelDescription buildMmm(const MmmParams& params) {
  if (!(params.height_m > 0.3 && params.height_m < 3.0)) throw std::invalid_argument("buildMmm: height must be in (0.3, 3) m");
  if (!(params.mass_kg > 1 && params.mass_kg < 500)) throw std::invalid_argument("buildMmm: mass must be in (1, 500) kg");
  Builder b{params.height_m, params.mass_kg, {}};
  const double H = b.H, M = b.M;

  // Root: absolute hip-centre position (slides along world axes) and X'Z'Y' orientation.
  const int root = b.add("root", -1, Vector3d::Zero());
  b.at(root).joints = {detail::freeSlide("RTtx_joint", kX), detail::freeSlide("RTty_joint", kY),
                       detail::freeSlide("RTtz_joint", kZ), detail::freeHinge("RTx_joint", kX),
                       detail::freeHinge("RTz_joint", kZ), detail::freeHinge("RTy_joint", kY)};
  b.mass(root, 0.11, {0, 0, F::kRootToPelvis - 0.0358}, detail::boxInertia(0.11 * M, Vector3d(0.19, 0.12, 0.10) * H));
  b.scoring(root, "root");
  b.col(root, "pelvis_col", {-0.032, 0, 0.015}, {0.032, 0, 0.015}, 0.045, kTrunk);

  const int bp = b.add("BP", root, {0, 0, F::kRootToPelvis});
  addBall(b.at(bp), "BP", {-50, 35, -45, 45, -20, 20});
  b.mass(bp, 0.10, {0, 0, F::kPelvisToBT - 0.0336}, detail::boxInertia(0.10 * M, Vector3d(0.16, 0.11, 0.06) * H));
  b.scoring(bp, "BP");
  b.col(bp, "abdomen_col", {-0.028, 0, 0.030}, {0.028, 0, 0.030}, 0.048, kTrunk);

  const int bt = b.add("BT", bp, {0, 0, F::kPelvisToBT});
  addBall(b.at(bt), "BT", {-35, 27, -36, 36, -20, 20});
  b.mass(bt, 0.17, {0, 0, F::kBTToClavicle - 0.0338}, detail::boxInertia(0.17 * M, Vector3d(0.174, 0.12, 0.188) * H));
  b.scoring(bt, "BT");
  b.col(bt, "thorax_low_col", {-0.024, 0, 0.060}, {0.024, 0, 0.060}, 0.054, kTrunk);
  b.col(bt, "thorax_high_col", {-0.024, 0, 0.133}, {0.024, 0, 0.133}, 0.054, kTrunk);

  const int bln = b.add("BLN", bt, {0, 0, F::kBTToNeck});
  addBall(b.at(bln), "BLN", {-45, 15, -15, 15, -20, 20});
  b.mass(bln, 0.024, {0, 0, F::kNeckToSkull - 0.015}, segmentInertia(0.024 * M, 0.03 * H, 0.026 * H, 2));
  b.scoring(bln, "BLN");
  b.col(bln, "neck_col", {0, 0, 0}, {0, 0, F::kNeckToSkull}, 0.024);

  const int bun = b.add("BUN", bln, {0, 0, F::kNeckToSkull});
  addBall(b.at(bun), "BUN", {-20, 30, -20, 20, -15, 15});
  b.mass(bun, 0.07, {0, 0, F::kSkullToTop - 0.065}, segmentInertia(0.07 * M, 0.13 * H, 0.05 * H, 2, 0.495 * 0.5));
  b.scoring(bun, "BUN");
  b.scoring(bun, "HeadTop", {0, 0, F::kSkullToTop});
  b.col(bun, "head_col", {0, 0.010, 0.045}, {0, 0.010, 0.080}, 0.050);

  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const double s = left ? -1.0 : 1.0;  // left limbs at −x
    const std::string P = left ? "L" : "R";
    // Arm. Limits: KIT model; z and y angles are mirror images between the sides.
    const int sc = b.add(P + "SC", bt, {s * F::kClavicleLateral, 0, F::kBTToClavicle});
    addBall(b.at(sc), P + "SC", {0, 0, -20, 20, -20, 20});
    b.mass(sc, 0.021, {s * F::kClavicleToShoulder * 0.5, 0, 0}, segmentInertia(0.021 * M, F::kClavicleToShoulder * H, 0.02 * H, 0));
    b.scoring(sc, P + "SC");
    b.col(sc, P + "clavicle_col", {0, 0, 0}, {s * F::kClavicleToShoulder, 0, 0}, 0.018);

    const int sh = b.add(P + "S", sc, {s * F::kClavicleToShoulder, 0, 0});
    addBall(b.at(sh), P + "S", left ? BallLimits{-70, 190, -70, 60, 0, 160} : BallLimits{-70, 190, -60, 70, -160, 0});
    b.mass(sh, 0.027, {0, 0, -0.436 * F::kUpperArm}, segmentInertia(0.027 * M, F::kUpperArm * H, 0.022 * H, 2, 0.322));
    b.scoring(sh, P + "S");
    b.col(sh, P + "upperarm_col", {0, 0, -0.025}, {0, 0, -F::kUpperArm + 0.025}, 0.022);

    const int el = b.add(P + "E", sh, {0, 0, -F::kUpperArm});
    addBall(b.at(el), P + "E", {0, 160, -90, 90, 0, 0}, {true, true, false});
    b.mass(el, 0.016, {0, 0, -0.430 * F::kForearm}, segmentInertia(0.016 * M, F::kForearm * H, 0.018 * H, 2, 0.303));
    b.scoring(el, P + "E");
    b.col(el, P + "forearm_col", {0, 0, -0.022}, {0, 0, -F::kForearm + 0.018}, 0.018);

    const int wr = b.add(P + "W", el, {0, 0, -F::kForearm});
    addBall(b.at(wr), P + "W", left ? BallLimits{-30, 20, 0, 0, -70, 90} : BallLimits{-30, 20, 0, 0, -90, 70},
            {true, false, true});
    b.mass(wr, 0.006, {0, 0, -0.506 * F::kHand}, segmentInertia(0.006 * M, F::kHand * H, 0.015 * H, 2, 0.297));
    b.scoring(wr, P + "W");
    b.scoring(wr, P + "Hand", {0, 0, -0.5 * F::kHand});
    b.scoring(wr, P + "Fingertip", {0, 0, -F::kHand});
    b.col(wr, P + "hand_col", {0, 0.004, -0.030}, {0, 0.004, -F::kHand + 0.014}, 0.014);

    // Leg.
    const int hip = b.add(P + "H", root, {s * F::kHipLateral, 0, 0});
    addBall(b.at(hip), P + "H", left ? BallLimits{-50, 95, -45, 45, -20, 65} : BallLimits{-50, 95, -45, 45, -65, 20});
    b.mass(hip, 0.14, {0, 0, -0.504 * F::kThigh}, segmentInertia(0.14 * M, F::kThigh * H, 0.035 * H, 2, 0.323));
    b.scoring(hip, P + "H");
    b.col(hip, P + "thigh_col", {0, 0, -0.040}, {0, 0, -F::kThigh + 0.030}, 0.033);

    const int knee = b.add(P + "K", hip, {0, 0, -F::kThigh});
    addBall(b.at(knee), P + "K", {-130, 0, 0, 0, 0, 0}, {true, false, false});
    b.mass(knee, 0.04, {0, 0, -0.433 * F::kShank}, segmentInertia(0.04 * M, F::kShank * H, 0.03 * H, 2, 0.302));
    b.scoring(knee, P + "K");
    b.col(knee, P + "shank_col", {0, 0, -0.030}, {0, 0, -F::kShank + 0.025}, 0.028);

    const int ankle = b.add(P + "A", knee, {0, 0, -F::kShank});
    addBall(b.at(ankle), P + "A", {-40, 30, -30, 30, -20, 20});
    b.mass(ankle, 0.013, {0, 0.0252, -F::kAnkleHeight + 0.019}, segmentInertia(0.013 * M, 0.152 * H, 0.02 * H, 1, 0.475));
    b.scoring(ankle, P + "A");
    b.scoring(ankle, P + "Sole", {0, 0, -F::kAnkleHeight});
    b.col(ankle, P + "foot_col", {0, -0.030, -F::kAnkleHeight + 0.016}, {0, 0.090, -F::kAnkleHeight + 0.016}, 0.016);
  }

  addMmmMarkerSites(b.bodies, H);

  ModelSpec spec;
  spec.name = "mmm";
  spec.comment = "MMM reference model (mmmsim), H = " + formatNumber(H) + " m, mass = " + formatNumber(M) +
                 " kg. World: x = subject's right, y = forward, z = up. Joint frames are world-aligned in the zero pose.";
  spec.bodies = std::move(b.bodies);
  // Parent/child pairs are filtered by MuJoCo itself; the full list comes from the
  // allowed-collision generator.
  ModelDescription description(std::move(spec));
  return params.allowed_collisions ? withAllowedCollisions(description, params.acm) : description;
}

}  // namespace mmmsim::models
