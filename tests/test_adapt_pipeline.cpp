// adapt's whole pipeline on ARMAR-III (validate/adapt): the scenario library and property tests on
// generated MMM motions with injected collisions and limit excursions. Every output must pass the
// unchanged checker with the same settings; passing inputs must come out as f2 gives them.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/scenarios/scenario.hpp"
#include "mmmsim/validate/adapt/adapt.hpp"

using namespace mmmsim;

namespace {

Motion scenario(const std::string& name) {
  const scenarios::Scenario s = scenarios::loadScenario(MMMSIM_SOURCE_DIR "/scenarios/data/" + name + ".json", mmmLayout());
  return scenarios::scenarioMotion(s, mmmLayout());
}

double maxAbsDifference(const Motion& a, const Motion& b) {
  if (a.frameCount() != b.frameCount()) return INFINITY;
  return (a.frames - b.frames).cwiseAbs().maxCoeff();
}

adapt::AdaptOptions options(double filter_hz, adapt::TimingMode timing = adapt::TimingMode::Stretch) {
  adapt::AdaptOptions o;
  o.filter.cutoff_hz = filter_hz;
  o.timing = timing;
  return o;
}

}  // namespace

TEST(AdaptPipeline, PassingScenariosComeOutAsF2GivesThem) {
  const auto robot = validate::armar3Robot();
  for (const char* name : {"wave", "reach_forward", "point", "bow"}) {
    const Motion mmm = scenario(name);
    const adapt::AdaptResult off = adapt::adaptMotion(mmm, robot, options(0));
    ASSERT_TRUE(off.input_check.result.pass) << name;
    EXPECT_TRUE(off.pass) << name;
    EXPECT_LE(maxAbsDifference(off.output, off.f2_raw), 1e-9) << name;
    EXPECT_EQ(off.retime.stretch, 1.0) << name;
    EXPECT_FALSE(off.retime.retimed) << name;
    const adapt::AdaptResult filtered = adapt::adaptMotion(mmm, robot, options(6));
    EXPECT_TRUE(filtered.pass) << name;
    EXPECT_LE(maxAbsDifference(filtered.output, filtered.f2_raw), 0.01) << name;
    EXPECT_GT(filtered.filter.frames_changed, 0) << name;
  }
}

TEST(AdaptPipeline, FailingScenariosPassInBothTimingModes) {
  const auto robot = validate::armar3Robot();
  for (const char* name : {"clap", "touch_head", "scratch_back", "fast_punch"}) {
    const Motion mmm = scenario(name);
    for (adapt::TimingMode timing : {adapt::TimingMode::Stretch, adapt::TimingMode::Keep}) {
      const adapt::AdaptResult r = adapt::adaptMotion(mmm, robot, options(6, timing));
      EXPECT_FALSE(r.input_check.result.pass) << name;
      EXPECT_TRUE(r.pass) << name << (timing == adapt::TimingMode::Stretch ? " stretch" : " keep")
                          << (r.unresolved.empty() ? std::string() : ": " + r.unresolved.front().message);
      // Not a frozen pose: the output moves as much as the human motion (within the robot's limits).
      const Eigen::VectorXd range_out = r.output.frames.colwise().maxCoeff() - r.output.frames.colwise().minCoeff();
      const Eigen::VectorXd range_f2 = r.f2_raw.frames.colwise().maxCoeff() - r.f2_raw.frames.colwise().minCoeff();
      if (timing == adapt::TimingMode::Stretch) {
        EXPECT_GT(range_out.sum(), 0.5 * range_f2.sum()) << name;
      }
    }
  }
}

TEST(AdaptPipeline, InjectedCollisionsAndExcursionsAreRepairedLocally) {
  // The wave scenario passes as f2 gives it. Into random windows of it are injected: the left arm
  // swung across the body (adduction into the torso: a collision) or the right elbow bent beyond
  // ARMAR-III's range (a limit excursion), minimum-jerk in and out. adapt must pass, and path
  // frames away from the window must be f2's output bit for bit.
  const auto robot = validate::armar3Robot();
  const Motion wave = scenario("wave");
  std::mt19937_64 rng(2026);
  std::uniform_int_distribution<int> start(150, wave.frameCount() - 400), length(60, 150);
  std::uniform_real_distribution<double> depth(0.9, 1.4);
  for (int trial = 0; trial < 4; ++trial) {
    Motion mmm = wave;
    const bool collision = trial % 2 == 0;
    const int first = start(rng), frames = length(rng);
    const int index = collision ? mmmLayout()->at("LS").offset + 2 : mmmLayout()->at("RE").offset;
    const double amount = collision ? -depth(rng) : depth(rng) + 1.5;
    for (int k = first; k < first + frames; ++k) {
      const double u = static_cast<double>(k - first) / frames;
      mmm.frames(k, index) += amount * std::pow(std::sin(M_PI * u), 2);
    }
    const adapt::AdaptResult r = adapt::adaptMotion(mmm, robot, options(0));
    const validate::ReasonCode injected = collision ? validate::ReasonCode::SelfCollision : validate::ReasonCode::JointLimit;
    EXPECT_GT(r.input_check.result.count(injected), 0) << "trial " << trial << ": the injection must fail the check with " << validate::codeName(injected);
    ASSERT_TRUE(r.pass) << "trial " << trial << (r.unresolved.empty() ? std::string() : ": " + r.unresolved.front().message);
    int changed_outside = 0;
    for (int k = 0; k < mmm.frameCount(); ++k) {
      if (k > first - 60 && k < first + frames + 60) continue;
      if (!(r.path.frames.row(k).array() == r.f2_raw.frames.row(k).array()).all()) ++changed_outside;
    }
    EXPECT_EQ(changed_outside, 0) << "trial " << trial << ": window " << first << "+" << frames;
    EXPECT_GT(std::count(r.path_frame_solved.begin(), r.path_frame_solved.end(), 1), 0) << "trial " << trial;
  }
}

TEST(AdaptPipeline, AnUnsatisfiableStartStateIsReportedAndNothingPasses) {
  const auto robot = validate::armar3Robot();
  adapt::AdaptOptions o = options(0);
  Motion start(robot->layout, 1);
  start.frames.setConstant(0.3);  // far from the motion's first frame
  o.check.start = start;
  const adapt::AdaptResult r = adapt::adaptMotion(scenario("wave"), robot, o);
  EXPECT_FALSE(r.pass);
  ASSERT_FALSE(r.unresolved.empty());
  EXPECT_EQ(r.unresolved.front().code, "START_STATE");
}
