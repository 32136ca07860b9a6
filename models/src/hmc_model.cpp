// The seed tracker's 14-DoF upper-body model (SPEC §4), sized from H with the MMM fractions.
#include "mmmsim/models/hmc_model.hpp"

#include <stdexcept>

#include "builder_util.hpp"
#include "mmmsim/models/mmm_model.hpp"

namespace mmmsim::models {

namespace {
using detail::capsule;
using detail::hinge;
using F = MmmSegmentFractions;
using Eigen::Vector3d;
using Eigen::Vector4d;
const Vector4d kSkin{0.85, 0.68, 0.55, 1.0};
const Vector4d kShirt{0.30, 0.45, 0.70, 1.0};
const Vector4d kScore{0.1, 0.8, 0.1, 1.0};
}  // namespace

ModelDescription buildHmc(const HmcParams& params) {
  if (!(params.height_m > 0.3 && params.height_m < 3.0)) throw std::invalid_argument("buildHmc: height must be in (0.3, 3) m");
  if (!(params.mass_kg > 1 && params.mass_kg < 500)) throw std::invalid_argument("buildHmc: mass must be in (1, 500) kg");
  const double H = params.height_m, M = params.mass_kg;
  const Vector3d kX = Vector3d::UnitX(), kY = Vector3d::UnitY(), kZ = Vector3d::UnitZ();
  // The HMC has no joint limits of its own (the tracker samples within the MMM's human limits);
  // its angles are unlimited here, as the seed's model.
  auto ball = [&](BodyDesc& b, const std::string& p, bool three) {
    b.joints.push_back(detail::freeHinge(p + "x_joint", kX));
    if (three) {
      b.joints.push_back(detail::freeHinge(p + "z_joint", kZ));
      b.joints.push_back(detail::freeHinge(p + "y_joint", kY));
    }
  };
  auto scoreSite = [&](BodyDesc& b, const std::string& name, const Vector3d& p) {
    b.sites.push_back(detail::site("score_" + name, p, SiteKind::Scoring, 0.01, kScore));
  };
  std::vector<BodyDesc> bodies;
  // Torso base = the MMM's BT joint (0.630 H above the floor): absolute position and X'Z'Y' angles.
  BodyDesc torso;
  torso.name = "torso";
  torso.joints = {detail::freeSlide("BTtx_joint", kX), detail::freeSlide("BTty_joint", kY), detail::freeSlide("BTtz_joint", kZ)};
  ball(torso, "BT", true);
  torso.mass = 0.42 * M;
  torso.com = Vector3d(0, 0, 0.1 * H);
  torso.inertia = detail::boxInertia(torso.mass, Vector3d(0.17, 0.11, 0.25) * H);
  {
    // Torso: a cylinder from the waist to the shoulders.
    GeomDesc g = capsule("torso_col", Vector3d(0, 0, -0.06 * H), Vector3d(0, 0, F::kBTToClavicle * H), 0.085 * H, kShirt);
    g.type = GeomType::Cylinder;
    torso.geoms.push_back(g);
  }
  scoreSite(torso, "BT", Vector3d::Zero());
  bodies.push_back(torso);
  // Head: a sphere on a short neck cylinder (welded to the torso).
  BodyDesc head;
  head.name = "head";
  head.parent = 0;
  head.pos = Vector3d(0, 0, (F::kBTToNeck + F::kNeckToSkull) * H);
  head.mass = 0.094 * M;
  head.com = Vector3d(0, 0, 0.065 * H);
  head.inertia = Vector3d::Constant(0.4 * head.mass * 0.06 * H * 0.06 * H);
  head.geoms.push_back(detail::sphere("head_col", Vector3d(0, 0.01 * H, 0.065 * H), 0.065 * H, kSkin));
  {
    GeomDesc neck = capsule("neck_col", Vector3d(0, 0, -0.03 * H), Vector3d(0, 0, 0.0), 0.026 * H, kSkin);
    neck.type = GeomType::Cylinder;
    head.geoms.push_back(neck);
  }
  scoreSite(head, "Head", Vector3d(0, 0.01 * H, 0.065 * H));
  scoreSite(head, "HeadTop", Vector3d(0, 0, F::kSkullToTop * H));
  bodies.push_back(head);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const double s = left ? -1.0 : 1.0;
    const std::string P = left ? "L" : "R";
    const int torso_index = 0;
    BodyDesc sh;
    sh.name = P + "S";
    sh.parent = torso_index;
    sh.pos = Vector3d(s * (F::kClavicleLateral + F::kClavicleToShoulder) * H, 0, F::kBTToClavicle * H);
    ball(sh, P + "S", true);
    sh.mass = 0.027 * M;
    sh.com = Vector3d(0, 0, -0.436 * F::kUpperArm * H);
    sh.inertia = detail::segmentInertia(sh.mass, F::kUpperArm * H, 0.022 * H, 2, 0.322);
    // Upper arm: a cone (tapered cylinder) drawn as a cylinder of the mean radius; the tracker
    // projects its contour from the radii given in its own code.
    GeomDesc ua = capsule(P + "upperarm_col", Vector3d(0, 0, -0.02 * H), Vector3d(0, 0, -(F::kUpperArm - 0.01) * H), 0.024 * H, kShirt);
    ua.type = GeomType::Cylinder;
    sh.geoms.push_back(ua);
    scoreSite(sh, P + "S", Vector3d::Zero());
    bodies.push_back(sh);
    const int sh_index = static_cast<int>(bodies.size()) - 1;
    BodyDesc el;
    el.name = P + "E";
    el.parent = sh_index;
    el.pos = Vector3d(0, 0, -F::kUpperArm * H);
    el.joints.push_back(hinge(P + "Ex_joint", kX, 0, 0));
    el.joints.back().limited = false;
    el.mass = 0.016 * M;
    el.com = Vector3d(0, 0, -0.430 * F::kForearm * H);
    el.inertia = detail::segmentInertia(el.mass, F::kForearm * H, 0.018 * H, 2, 0.303);
    GeomDesc fa = capsule(P + "forearm_col", Vector3d(0, 0, -0.01 * H), Vector3d(0, 0, -F::kForearm * H), 0.019 * H, kSkin);
    fa.type = GeomType::Cylinder;
    el.geoms.push_back(fa);
    scoreSite(el, P + "E", Vector3d::Zero());
    scoreSite(el, P + "W", Vector3d(0, 0, -F::kForearm * H));
    bodies.push_back(el);
    BodyDesc hand;
    hand.name = P + "Hand";
    hand.parent = static_cast<int>(bodies.size()) - 1;
    hand.pos = Vector3d(0, 0, -F::kForearm * H);
    hand.geoms.push_back(detail::sphere(P + "hand_col", Vector3d(0, 0, -0.045 * H), 0.03 * H, kSkin));
    scoreSite(hand, P + "Hand", Vector3d(0, 0, -0.045 * H));
    bodies.push_back(hand);
  }
  ModelSpec spec;
  spec.name = "hmc";
  spec.comment = "HMC: the 14-DoF upper-body model of the seed's markerless tracker (mmmsim). World-aligned zero pose.";
  spec.bodies = std::move(bodies);
  ModelDescription description(std::move(spec));
  return params.allowed_collisions ? withAllowedCollisions(description, params.acm) : description;
}

}  // namespace mmmsim::models
