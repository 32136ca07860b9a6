#pragma once
// The 14-DoF upper-body human model of the seed's markerless tracker (SPEC §4): base translation
// (BTtx, BTty, BTtz; slides, absolute position of the torso base) and rotation (BTx, BTz, BTy,
// X'Z'Y'), shoulders LS/RS (x, z, y), elbows LEx/REx. Primitive shapes sized from H with the MMM
// fractions: cylinders (torso, neck, upper arms, forearms; MuJoCo has no cones) and spheres (head,
// hands); world-aligned zero pose, angles unlimited.
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/models/allowed_collisions.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

struct HmcParams {
  double height_m = kDefaultBodyHeight_m;  ///< body height H [m]
  double mass_kg = 70.0;   ///< only used to give the bodies plausible inertia
  /// Add the generated allowed-collision list (<contact><exclude>) to the model.
  bool allowed_collisions = true;
  AcmOptions acm;  ///< sampling options of that list
};

/// Bodies "torso", "head" (welded), "LS", "LE", "RS", "RE", "LHand", "RHand" (welded);
/// sites "score_Head", "score_LS", "score_LE", "score_LHand", ... .
ModelDescription buildHmc(const HmcParams& params = {});

}  // namespace mmmsim::models
