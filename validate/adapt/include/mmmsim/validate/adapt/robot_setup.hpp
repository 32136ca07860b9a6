#pragma once
// What adapt needs to know of a robot beyond the checker's Robot: its MMM converter (f2 for
// ARMAR-III), the segments and hands it matches (the correspondence `mmmsim score` uses), the
// bounds and rate limits it plans against (the checker's, margins applied), and the deviation
// measure of the report.
#include <memory>
#include <string>
#include <vector>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/validate/adapt/adapt.hpp"

namespace mmmsim::adapt {

struct RobotSetup {
  std::shared_ptr<const validate::Robot> robot;
  std::shared_ptr<const converters::ArmarCorrespondence> correspondence;
  std::shared_ptr<const converters::MmmToArmar> f2;
  struct Segment {
    std::string name, body_name;
    int body = -1;
  };
  struct Hand {
    std::string name;
    int body = -1;  ///< wrist centre
    double arm_length_m = 0;
  };
  std::vector<Segment> segments;
  std::vector<Hand> hands;
};

/// True for the robots adapt reaches through a closed-form converter (ARMAR-III: f2).
bool hasClosedFormConverter(const validate::Robot& robot);

/// ARMAR-III's setup; UsageError for a robot without an MMM converter.
RobotSetup robotSetup(const std::shared_ptr<const validate::Robot>& robot);

struct PlanningBounds {
  Eigen::VectorXd lower, upper;  ///< per trajectory column, MuJoCo units: range ∓ the checker's margin ∓ 1e-6
  RateLimits rates;              ///< per column: velocity and acceleration limits (unlimited → 1e9)
};
PlanningBounds planningBounds(const validate::Trajectory& t, const validate::Limits& limits, const validate::CheckOptions& options);

RetargetSetup retargetSetup(const RobotSetup& setup, const validate::Trajectory& t, const PlanningBounds& bounds);

/// Fills out.segments / out.hands / frame_largest_deviation: `adapted` against `f2_raw` (both
/// path frames × columns, MuJoCo units, bound like `t`).
void measureDeviation(const RobotSetup& setup, const validate::Trajectory& t, const FrameMatrix& f2_raw, const FrameMatrix& adapted,
                      AdaptResult& out);

}  // namespace mmmsim::adapt
