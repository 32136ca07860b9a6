#include "mmmsim/validate/adapt/robot_setup.hpp"

#include <cmath>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::adapt {
namespace {

using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

constexpr double kBoundSlack = 1e-6;  // plan strictly inside the checker's allowed range

// Segment weights [per rad²]: what the robot should give up last. The base and the torso carry
// every other segment (turning them to clear a hand would move the whole robot away from the
// human), the head is watched by people; the arms give way first, the hands most.
constexpr double kBaseWeight = 4.0, kHeadWeight = 2.0;
double segmentWeight(const std::string& segment) {
  if (segment == "root" || segment == "torso") return kBaseWeight;
  if (segment == "head" || segment == "neck") return kHeadWeight;
  if (segment.rfind("hand", 0) == 0) return 0.5;
  return 1.0;  // neck, upper arms, forearms
}
constexpr double kHandPositionWeight = 2.0;  // per (fraction of the arm length)²: 5 % of the arm ~ 0.07 rad of segment error
constexpr double kUnlimitedRate = 1e9;

void setQpos(sim::Data& data, const validate::Trajectory& t, const double* row) {
  mjData* d = data.get();
  for (size_t j = 0; j < t.joints.size(); ++j) d->qpos[t.joints[j].qpos_adr] = row[j];
  data.kinematics();
}

}  // namespace

bool hasClosedFormConverter(const validate::Robot& robot) { return robot.description && robot.name == "armar3"; }

RobotSetup robotSetup(const std::shared_ptr<const validate::Robot>& robot) {
  if (!robot || !hasClosedFormConverter(*robot))
    throw UsageError("adapt needs a robot with an MMM converter (known: armar3)");
  RobotSetup s;
  s.robot = robot;
  s.correspondence = std::make_shared<const converters::ArmarCorrespondence>(*robot->description);
  s.f2 = std::make_shared<const converters::MmmToArmar>(s.correspondence);
  for (const converters::SegmentCorrespondence& c : s.correspondence->segments())
    s.segments.push_back({c.segment, c.armar_body, robot->model.requireBody(c.armar_body)});
  // Hand = the wrist centre, arm length = shoulder → elbow → wrist at the zero pose (as `score`).
  sim::Data zero(robot->model);
  mj_kinematics(robot->model.get(), zero.get());
  const auto pos = [&](const std::string& body) { return Eigen::Map<const Eigen::Vector3d>(zero->xpos + 3 * robot->model.requireBody(body)); };
  for (const char* side : {"L", "R"}) {
    const std::string S = side;
    const double length = (pos("Elbow_" + S) - pos("Shoulder_1_" + S)).norm() + (pos("Wrist_1_" + S) - pos("Elbow_" + S)).norm();
    s.hands.push_back({S == "L" ? "hand_l" : "hand_r", robot->model.requireBody("Wrist_1_" + S), length});
  }
  return s;
}

PlanningBounds planningBounds(const validate::Trajectory& t, const validate::Limits& limits, const validate::CheckOptions& options) {
  const int n = t.jointCount();
  PlanningBounds b;
  b.lower.resize(n), b.upper.resize(n), b.rates.velocity.resize(n), b.rates.acceleration.resize(n);
  for (int j = 0; j < n; ++j) {
    const validate::JointLimit& l = limits.joint[static_cast<size_t>(j)];
    const double margin = l.margin.value_or(t.joints[static_cast<size_t>(j)].translation ? options.limit_margin_m : options.limit_margin_rad);
    b.lower[j] = l.lo + margin + kBoundSlack;
    b.upper[j] = l.hi - margin - kBoundSlack;
    if (b.lower[j] > b.upper[j]) b.lower[j] = b.upper[j] = 0.5 * (l.lo + l.hi);  // a range narrower than its margins
    b.rates.velocity[j] = std::isfinite(l.velocity) ? l.velocity : kUnlimitedRate;
    b.rates.acceleration[j] = std::isfinite(l.acceleration) ? l.acceleration : kUnlimitedRate;
  }
  return b;
}

RetargetSetup retargetSetup(const RobotSetup& setup, const validate::Trajectory& t, const PlanningBounds& bounds) {
  RetargetSetup r;
  r.model = &setup.robot->model;
  for (const validate::JointBinding& j : t.joints) r.qpos_adr.push_back(j.qpos_adr);
  r.lower = bounds.lower;
  r.upper = bounds.upper;
  for (const RobotSetup::Segment& s : setup.segments) r.segments.push_back({s.name, s.body, segmentWeight(s.name)});
  for (const RobotSetup::Hand& h : setup.hands) r.hands.push_back({h.name, h.body, h.arm_length_m, kHandPositionWeight});
  return r;
}

void measureDeviation(const RobotSetup& setup, const validate::Trajectory& t, const FrameMatrix& f2_raw, const FrameMatrix& adapted,
                      AdaptResult& out) {
  sim::Data a(setup.robot->model), b(setup.robot->model);
  std::vector<std::vector<double>> seg(setup.segments.size()), hand_mm(setup.hands.size()), hand_fr(setup.hands.size());
  out.largest_deviation_deg = 0;
  out.frame_largest_deviation = -1;
  for (int k = 0; k < adapted.rows() && k < f2_raw.rows(); ++k) {
    setQpos(a, t, &adapted(k, 0));
    setQpos(b, t, &f2_raw(k, 0));
    for (size_t s = 0; s < setup.segments.size(); ++s) {
      const int body = setup.segments[s].body;
      const Eigen::Matrix3d Ra = Eigen::Map<const RowMat3>(a->xmat + 9 * body), Rb = Eigen::Map<const RowMat3>(b->xmat + 9 * body);
      const double deg = rotationDistance(Ra, Rb) * 180.0 / M_PI;
      seg[s].push_back(deg);
      if (deg > out.largest_deviation_deg) out.largest_deviation_deg = deg, out.frame_largest_deviation = k;
    }
    for (size_t h = 0; h < setup.hands.size(); ++h) {
      const int body = setup.hands[h].body;
      const double mm = (Eigen::Map<const Eigen::Vector3d>(a->xpos + 3 * body) - Eigen::Map<const Eigen::Vector3d>(b->xpos + 3 * body)).norm() * 1000.0;
      hand_mm[h].push_back(mm);
      hand_fr[h].push_back(mm / (setup.hands[h].arm_length_m * 1000.0));
    }
  }
  out.segments.clear();
  out.hands.clear();
  for (size_t s = 0; s < setup.segments.size(); ++s)
    out.segments.push_back({setup.segments[s].name, setup.segments[s].body_name, validate::summarize(seg[s])});
  for (size_t h = 0; h < setup.hands.size(); ++h)
    out.hands.push_back({setup.hands[h].name, validate::summarize(hand_mm[h]), validate::summarize(hand_fr[h]), setup.hands[h].arm_length_m * 1000.0});
}

}  // namespace mmmsim::adapt
