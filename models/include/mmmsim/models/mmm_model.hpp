#pragma once
// The 52-DoF MMM reference model (SPEC §2) as a ModelDescription, parameterised by body height
// and mass. In the zero pose every joint frame is aligned with the world (x = subject's right,
// y = forward, z = up). The root body sits at the world origin; RTtx/RTty/RTtz are the absolute
// root (hip-centre) position, so the standing zero pose has RTtz = 0.530 H.
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/models/allowed_collisions.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

struct MmmParams {
  double height_m = kDefaultBodyHeight_m;  ///< body height H [m]
  double mass_kg = 70.0;   ///< total body mass [kg]
  /// Add the generated allowed-collision list (<contact><exclude>) to the model.
  bool allowed_collisions = true;
  AcmOptions acm;  ///< sampling options of that list
};

/// Segment lengths of the KIT reference model as fractions of H (kinematics_facts §2.1).
struct MmmSegmentFractions {
  static constexpr double kRootToPelvis = 0.040;   ///< root (hip-joint height) → BP, up
  static constexpr double kPelvisToBT = 0.060;     ///< BP → BT, up
  static constexpr double kBTToClavicle = 0.188;   ///< BT → LSC/RSC, up
  static constexpr double kClavicleLateral = 0.087;///< midline → LSC, sideways
  static constexpr double kClavicleToShoulder = 0.023;  ///< LSC → LS, sideways
  static constexpr double kUpperArm = 0.188;       ///< LS → LE, down
  static constexpr double kForearm = 0.145;        ///< LE → LW, down
  static constexpr double kHand = 0.108;           ///< LW → fingertips, down
  static constexpr double kBTToNeck = 0.210;       ///< BT → BLN, up
  static constexpr double kNeckToSkull = 0.030;    ///< BLN → BUN, up
  static constexpr double kSkullToTop = 0.130;     ///< BUN → top of head, up
  static constexpr double kHipLateral = 0.052;     ///< root → LH, sideways
  static constexpr double kThigh = 0.245;          ///< LH → LK, down
  static constexpr double kShank = 0.246;          ///< LK → LA, down
  static constexpr double kAnkleHeight = 0.039;    ///< LA → sole, down
  static constexpr double kRootHeight = 0.530;     ///< floor → root (hip-joint height)
};

/// Builds the model: bodies "root", "BP", "BT", "BLN", "BUN", "LSC", "LS", "LE", "LW", "RSC", ...,
/// "LH", "LK", "LA", "RH", "RK", "RA"; joints `<KIT><axis>_joint`; KIT and CMU marker sites
/// ("kit_<label>", "cmu_<label>"), scoring sites ("score_<joint>", "score_LHand", "score_LFingertip",
/// "score_HeadTop", ...). Contact excludes: adjacent pairs only (run the allowed-collision
/// generator for the full list). Throws std::invalid_argument for non-positive height or mass.
ModelDescription buildMmm(const MmmParams& params = {});

}  // namespace mmmsim::models
