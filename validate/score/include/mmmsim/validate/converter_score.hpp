#pragma once
// Converter accuracy scored on the models themselves (SPEC §6, `mmmsim score`): an MMM motion and
// its conversion to ARMAR-III (f2) are replayed in MuJoCo (sim::Model of both), and per segment
// the orientation difference between the two models is measured, as well as the hand position
// relative to the shoulder normalised by arm length. Summaries: mean, median, p95, max.
#include <string>
#include <vector>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/core/motion.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::validate {

/// mean, median, 95th percentile (linear interpolation between order statistics), max.
struct Summary {
  double mean = 0, median = 0, p95 = 0, max = 0;
};
Summary summarize(std::vector<double> values);

struct SegmentScore {
  std::string segment;     ///< "torso", "head", "upperarm_l", ... (converters::SegmentCorrespondence)
  std::string mmm_body, robot_body;  ///< the robot's body: ARMAR-III's, or the definition robot's
  bool exact_by_structure = true;  ///< false: the structures differ here, the error is expected
  std::vector<double> error_deg;   ///< per frame: angle between the two segment frames [deg]
  Summary summary;
};

struct HandScore {
  std::string side;  ///< "l" / "r"
  /// Per frame: |d_mmm − d_armar|, d = (hand − shoulder) / arm length in the torso frame
  /// (dimensionless: 0.01 = 1 % of the arm length). Hand = the wrist centre (where the hand
  /// attaches: MMM LW joint, ARMAR Wrist 1/2 axes); shoulder = the shoulder joint centre;
  /// arm length = shoulder→elbow + elbow→wrist of each model at its zero pose.
  std::vector<double> error;
  Summary summary;
  double mmm_arm_length_mm = 0, armar_arm_length_mm = 0;
};

struct ConverterScore {
  std::string from = "mmm", to = "armar3";
  int frames = 0;
  int marked_frames = 0;  ///< frames f2 marked (outside the robot's limits, heading undefined)
  double marked_share = 0;
  int clamped_frames = 0;  ///< with clamping: frames where a joint was clamped
  bool clamped = false;
  std::vector<SegmentScore> segments;
  std::vector<HandScore> hands;
  std::vector<converters::F2Flags> flags;  ///< per frame
};

struct ScoreOptions {
  bool clamp = false;  ///< score the clamped conversion (clampToRanges) instead of the raw one
};

/// The generic retargeting (converters/robot_retarget) of `mmm` onto a robot given by its
/// definition, scored per definition segment: the angle between the robot body and its aligned
/// MMM segment (RobotRetarget::segmentErrorsDeg: the alignment maps the MMM zero pose to the
/// robot's reference pose). No hand scores (the retargeting scales the hands' landmarks by the limb
/// ratio, so a position error would measure the scaling). `robot_model`: the model the retarget
/// was made for (body names); `to` = robot_name.
ConverterScore scoreMmmToRobot(const Motion& mmm, const converters::RobotRetarget& retarget, const mjModel& robot_model,
                               const std::string& robot_name);

/// Converts `mmm` (mmmLayout()) with f2 and scores it. `mmm_model` and `armar_model` are the
/// descriptions both MuJoCo models are compiled from (buildMmm / buildArmar3, maybe profiled).
ConverterScore scoreMmmToArmar(const Motion& mmm, const models::ModelDescription& mmm_model,
                               const models::ModelDescription& armar_model, const ScoreOptions& options = {});

/// Scores an ARMAR-III motion made by any converter (armar3Layout(), same frames as `mmm`; e.g. the
/// generic retargeting) with the same measure: segments and hands as scoreMmmToArmar, no flags.
ConverterScore scoreArmarMotion(const Motion& mmm, const Motion& armar, const models::ModelDescription& mmm_model,
                                const models::ModelDescription& armar_model);

}  // namespace mmmsim::validate
