#pragma once
// The sensorimotor model of Soechting & Flanders (J Neurophysiol 62(2), 1989) as used by Asfour &
// Dillmann (IROS 2003) to make arm postures human-like: from the target in shoulder spherical
// coordinates it predicts the orientation of the upper arm and the forearm. The coefficients
// live in ONE table (kSoechtingFlanders1989) so they can be corrected in one place.
//
// Conventions (the paper studied the right arm; the left arm is its mirror image):
// - shoulder frame: origin at the shoulder joint centre, axes of the torso (x = right, y = forward,
//   z = up);
// - target: distance R [cm], azimuth χ [deg] in the horizontal plane from straight ahead, positive
//   towards the arm's own side (lateral), elevation ψ [deg] above the horizontal plane;
// - upper arm: elevation θ [deg] from the downward vertical (0 = hanging), yaw η [deg] from straight
//   ahead, positive lateral; forearm: elevation β [deg] from the UPWARD vertical (90 = horizontal),
//   yaw α [deg] likewise.
#include <Eigen/Core>

namespace mmmsim::converters {

/// angle_deg = c0 + c1·u + c2·ψ with u = R [cm] for the elevations and u = χ [deg] for the yaws.
struct LinearFit {
  double c0, c1, c2;
};

struct SoechtingFlandersTable {
  LinearFit upperarm_elevation;  ///< θ(R, ψ)
  LinearFit upperarm_yaw;        ///< η(χ, ψ)
  LinearFit forearm_elevation;   ///< β(R, ψ)
  LinearFit forearm_yaw;         ///< α(χ, ψ)
};

/// The coefficients as commonly cited (SPEC §5).
inline constexpr SoechtingFlandersTable kSoechtingFlanders1989{
    {-4.0, 1.10, 0.90},   // θ = −4.0 + 1.10 R + 0.90 ψ
    {13.2, 0.86, 0.11},   // η = 13.2 + 0.86 χ + 0.11 ψ
    {39.4, 0.54, -1.06},  // β = 39.4 + 0.54 R − 1.06 ψ
    {-10.0, 1.08, -0.35}, // α = −10.0 + 1.08 χ − 0.35 ψ
};

struct ArmPosturePrediction {
  double distance_cm = 0, azimuth_deg = 0, elevation_deg = 0;  ///< the target (R, χ, ψ)
  double theta_deg = 0, eta_deg = 0, beta_deg = 0, alpha_deg = 0;
  Eigen::Vector3d upperarm_dir = Eigen::Vector3d::Zero();  ///< unit, shoulder → elbow, in the shoulder frame
  Eigen::Vector3d forearm_dir = Eigen::Vector3d::Zero();   ///< unit, elbow → wrist, in the shoulder frame
};

/// side: 0 left, 1 right. `p_shoulder_target_mm` is the target in the shoulder frame [mm].
ArmPosturePrediction predictArmPosture(const Eigen::Vector3d& p_shoulder_target_mm, int side,
                                       const SoechtingFlandersTable& table = kSoechtingFlanders1989);

}  // namespace mmmsim::converters
