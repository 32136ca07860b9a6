#include "mmmsim/tracker/hmc_from_models.hpp"

#include <stdexcept>

#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::tracker {

namespace {

using models::BodyDesc;
using models::GeomDesc;
using models::GeomType;

const BodyDesc& requireBody(const models::ModelDescription& d, const std::string& name) {
  const int i = d.bodyIndex(name);
  if (i < 0) throw std::invalid_argument("hmc description has no body '" + name + "'");
  return d.body(i);
}

Eigen::Vector3d requireSite(const BodyDesc& b, const std::string& name) {
  for (const auto& s : b.sites)
    if (s.name == name) return s.pos;
  throw std::invalid_argument("hmc body '" + b.name + "' has no site '" + name + "'");
}

// A body's geoms as primitives of `segment`, moved into the segment frame by (R, t).
void addGeoms(HmcGeometry& g, const BodyDesc& b, Segment segment, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, Skin skin) {
  for (const GeomDesc& geom : b.geoms) {
    if (geom.role != models::GeomRole::Collision && geom.role != models::GeomRole::Visual) continue;
    Primitive p;
    p.segment = segment;
    p.skin = skin;
    switch (geom.type) {
      case GeomType::Sphere:
        p.shape = Shape::Sphere;
        p.p0_seg_m = p.p1_seg_m = R * geom.pos + t;
        p.r0_m = p.r1_m = geom.size[0];
        break;
      case GeomType::Capsule:
      case GeomType::Cylinder: {
        p.shape = geom.type == GeomType::Capsule ? Shape::Capsule : Shape::Cone;
        Eigen::Vector3d a, c;
        if (geom.fromto) {
          a = (*geom.fromto)[0];
          c = (*geom.fromto)[1];
        } else {
          const Eigen::Vector3d half = geom.quat * Eigen::Vector3d(0, 0, geom.size[1]);
          a = geom.pos - half;
          c = geom.pos + half;
        }
        p.p0_seg_m = R * a + t;
        p.p1_seg_m = R * c + t;
        p.r0_m = p.r1_m = geom.size[0];
        break;
      }
      default:
        continue;  // boxes and ellipsoids are not in the hmc
    }
    g.primitives.push_back(p);
  }
}

}  // namespace

double modelsTorsoOffset(double height_m) {
  using F = models::MmmSegmentFractions;
  return (F::kRootToPelvis + F::kPelvisToBT) * height_m;
}

HmcGeometry hmcGeometryFromDescription(const models::ModelDescription& d, double height_m, Appearance appearance) {
  HmcGeometry g;
  g.height_m = height_m;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // The models' torso frame in the tracker's base frame.
  const Eigen::Vector3d p_base_torso(0, 0, modelsTorsoOffset(height_m));
  const BodyDesc& torso = requireBody(d, "torso");
  const BodyDesc& head = requireBody(d, "head");
  addGeoms(g, torso, Segment::Torso, I, p_base_torso, Skin::None);
  const Eigen::Matrix3d R_torso_head = head.quat.toRotationMatrix();
  const Eigen::Vector3d p_base_head = p_base_torso + head.pos;
  addGeoms(g, head, Segment::Head, R_torso_head, p_base_head, Skin::Head);
  g.p_torso_head_m = R_torso_head * requireSite(head, "score_Head") + p_base_head;
  for (Side side : kSides) {
    const std::string P = side == Side::Left ? "L" : "R";
    const BodyDesc& sh = requireBody(d, P + "S");
    const BodyDesc& el = requireBody(d, P + "E");
    const BodyDesc& hand = requireBody(d, P + "Hand");
    g.p_torso_shoulder_m[side] = p_base_torso + sh.pos;
    g.upper_arm_m = -el.pos.z();
    g.forearm_m = -hand.pos.z();
    addGeoms(g, sh, upperArm(side), I, Eigen::Vector3d::Zero(), Skin::None);
    addGeoms(g, el, forearm(side), I, Eigen::Vector3d::Zero(), Skin::Forearm);
    addGeoms(g, hand, forearm(side), I, hand.pos, Skin::Hand);
    g.wrist_to_hand_m = -requireSite(hand, "score_" + P + "Hand").z();
  }
  if (appearance == Appearance::RenderedHuman) {
    g.wrist_to_hand_m = 0.5 * models::MmmSegmentFractions::kHand * height_m;
    setHumanAppearance(g);
  } else {
    g.updateSkinCentroids(false);
  }
  // Limits: the MMM's human limits for the shoulders and elbows; the base within a workspace.
  models::MmmParams mmm_params;
  mmm_params.height_m = height_m;
  const models::ModelDescription mmm = models::buildMmm(mmm_params);
  const char* names[kHmcDof] = {nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, "LSx_joint", "LSz_joint",
                                "LSy_joint", "LEx_joint", "RSx_joint", "RSz_joint", "RSy_joint", "REx_joint"};
  const double pi = 3.14159265358979323846;
  g.lower << -10, -10, 0, -pi, -pi, -pi, 0, 0, 0, 0, 0, 0, 0, 0;
  g.upper << 10, 10, 3, pi, pi, pi, 0, 0, 0, 0, 0, 0, 0, 0;
  for (int i = kLSx; i < kHmcDof; ++i) {
    const int q = mmm.jointIndex(names[i]);
    if (q < 0) throw std::invalid_argument(std::string("MMM description has no joint ") + names[i]);
    g.lower[i] = mmm.joint(q).range_lo;
    g.upper[i] = mmm.joint(q).range_hi;
  }
  return g;
}

HmcGeometry scaledGeometry(const HmcGeometry& unit, double height_m) {
  HmcGeometry g = unit;
  g.height_m = height_m;
  for (auto& p : g.p_torso_shoulder_m) p *= height_m;
  g.upper_arm_m *= height_m;
  g.forearm_m *= height_m;
  g.wrist_to_hand_m *= height_m;
  g.p_torso_head_m *= height_m;
  for (Primitive& p : g.primitives) {
    p.p0_seg_m *= height_m;
    p.p1_seg_m *= height_m;
    p.r0_m *= height_m;
    p.r1_m *= height_m;
    p.radii_m *= height_m;
  }
  g.p_torso_head_cue_m *= height_m;
  g.p_forearm_hand_cue_m *= height_m;
  g.lower.head<3>() = unit.lower.head<3>();
  g.upper.head<3>() = unit.upper.head<3>();
  return g;
}

HmcGeometry hmcGeometryFromModels(double height_m) {
  // Building the descriptions is not free; every size of the hmc is a fraction of H, so the
  // model of H = 1 m is built once and scaled (tested against buildHmc(H) directly).
  static const HmcGeometry unit = [] {
    models::HmcParams p;
    p.height_m = 1.0;
    return hmcGeometryFromDescription(models::buildHmc(p), 1.0);
  }();
  return scaledGeometry(unit, height_m);
}

}  // namespace mmmsim::tracker
