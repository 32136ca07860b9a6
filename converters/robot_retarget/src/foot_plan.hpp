#pragma once
// Where each robot foot goes, decided once from a first retargeting pass: stance feet stay on
// their pins; a swing foot moves from its lift-off pin to its touch-down pin along the human's
// progress (the human foot's share of its horizontal path), at least `clearance_m` above the
// floor between two ramps, so that it is never near the floor while it moves (FOOT_SKATING
// counts a foot ≤ 20 mm high as standing). A flight phase (no foot in stance) becomes support:
// the feet that took off stay on their pins until the landing, and the rest of the motion is
// shifted back by the flight's displacement (a robot slowed down cannot fly; README.md).
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace mmmsim::converters::robot_retarget_detail {

/// A swing foot's share of the clearance above which it moves sideways: 0.6 × 40 mm = 24 mm, above
/// FOOT_SKATING's 20 mm stance height (low and moving, even slowly, is a sliding stance foot).
constexpr double kSwingMoveShare = 0.6;

struct FootPlanInput {
  std::vector<double> t_s;                                        ///< per frame
  std::vector<std::vector<std::optional<Eigen::Vector3d>>> pins;  ///< per foot, per frame: the first pass's pin (robot world, m)
  std::vector<std::vector<Eigen::Vector3d>> mmm_ankle_m;          ///< per foot, per frame: the human ankle (MMM world)
  std::vector<std::vector<Eigen::Vector3d>> site_m;               ///< per foot, per frame: the first pass's site (robot world)
  std::vector<double> mmm_standing_ankle_z_m;                     ///< per foot: the ankle's height standing on the MMM floor
  double leg_ratio = 1;                                           ///< robot / human, for the human's foot lift
};

struct FootPlanSettings {
  double clearance_m = 0.04;        ///< a swing foot's lowest point between the ramps
  double ramp_s = 0.1;              ///< rise and descent (at most a third of the swing)
  double merge_distance_m = 0.02;   ///< a swing shorter than merge_s that returns within this is no step …
  double merge_s = 0.2;             ///< … the stance continues on its pin
  bool flight_to_support = true;    ///< flight phases become support (else they are left as they are)
  double min_double_support_s = 0.2;  ///< a hand-over from one foot to the other keeps both down this long …
  double min_swing_s = 0.15;        ///< … as far as the swings keep this
};

struct FootPlan {
  std::vector<std::vector<char>> stance;                          ///< per foot, per frame: on its pin
  std::vector<std::vector<std::optional<Eigen::Vector3d>>> target;  ///< per foot, per frame: pin or swing point (site, m)
  std::vector<std::vector<double>> lift_m;                        ///< per foot, per frame: lowest sole point at least this high
  std::vector<Eigen::Vector3d> shift_m;                           ///< per frame: added to the pelvis target (flights)
  int flights = 0, flight_frames = 0, merged_swings = 0;
  int lengthened_double_supports = 0;
  double largest_flight_shift_m = 0;
};

FootPlan planFeet(const FootPlanInput& in, const FootPlanSettings& settings);

}  // namespace mmmsim::converters::robot_retarget_detail
