#pragma once
// The tracker's hmc geometry taken from the models library: kinematic offsets, primitive shapes
// and the head/hand points from models::buildHmc, joint limits from the MMM's human limits
// (models::buildMmm; the hmc model itself is unlimited).
//
// One difference is bridged here: models::buildHmc puts the torso frame at the MMM's BT joint
// (0.630 H above the floor), while f1 maps the hmc base translation onto the MMM root (hip-joint
// height, 0.530 H). The tracker's base is the MMM root, so that its hmc output goes through f1 to
// the right MMM root; the models' torso frame sits 0.100 H above it along the torso's z axis.
#include "mmmsim/tracker/hmc_body.hpp"

namespace mmmsim::models {
class ModelDescription;
}

namespace mmmsim::tracker {

/// Height of the models' hmc torso frame above the tracker's base (m): (0.040 + 0.060)·H.
double modelsTorsoOffset(double height_m);

/// What the primitives and the reported hand point are.
enum class Appearance {
  /// The description's own geoms and its score_LHand/score_RHand sites (tests against MuJoCo).
  Model,
  /// The mmmsim human as the renderer draws it (setHumanAppearance) and the MMM hand centre
  /// (half the hand length below the wrist, where the ground truth's hand point is): the tracker.
  RenderedHuman,
};

/// Geometry of the given hmc description (built for `height_m`).
HmcGeometry hmcGeometryFromDescription(const models::ModelDescription& hmc, double height_m,
                                       Appearance appearance = Appearance::RenderedHuman);

/// models::buildHmc(height) → geometry: the tracker's default GeometryFactory. Built once for
/// H = 1 m and scaled (all hmc sizes are fractions of H).
HmcGeometry hmcGeometryFromModels(double height_m);

/// A geometry of H = 1 m scaled to `height_m` (lengths and radii; limits unchanged).
HmcGeometry scaledGeometry(const HmcGeometry& unit, double height_m);

}  // namespace mmmsim::tracker
