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

/// A slow MMM motion near the zero pose: the arms swing a little forwards and out (in range, clear
/// of the body, within ARMAR-III's 1 rad/s and 10 rad/s²), random per seed.
Motion gentleMotion(std::mt19937_64& rng, int frames) {
  std::uniform_real_distribution<double> amplitude(0.1, 0.35), phase(0, 2 * M_PI), frequency(0.1, 0.25);
  Motion m(mmmLayout(), frames);
  const auto& layout = *mmmLayout();
  const int ls = layout.at("LS").offset, rs = layout.at("RS").offset, le = layout.at("LE").offset, re = layout.at("RE").offset;
  struct Wave {
    int index;
    double a, f, p, bias;
  };
  std::vector<Wave> waves = {{ls + 0, -amplitude(rng), frequency(rng), phase(rng), -0.3},  // LS x: flexion (arm forward)
                             {rs + 0, -amplitude(rng), frequency(rng), phase(rng), -0.3},
                             {ls + 2, amplitude(rng), frequency(rng), phase(rng), 0.45},   // LS y: abduction (left: +)
                             {rs + 2, -amplitude(rng), frequency(rng), phase(rng), -0.45},
                             {le + 0, -amplitude(rng), frequency(rng), phase(rng), -0.6},  // elbow flexion
                             {re + 0, -amplitude(rng), frequency(rng), phase(rng), -0.6}};
  for (int k = 0; k < frames; ++k) {
    const double t = k * 0.01;
    m.timestamps_ms[static_cast<size_t>(k)] = k * 10.0;
    for (const Wave& w : waves) m.frames(k, w.index) = w.bias + w.a * (1 - std::cos(2 * M_PI * w.f * t + w.p)) * 0.5;
  }
  return m;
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
  const auto robot = validate::armar3Robot();
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 4; ++trial) {
    Motion mmm = gentleMotion(rng, 600);
    const adapt::AdaptResult clean = adapt::adaptMotion(mmm, robot, options(0));
    ASSERT_TRUE(clean.input_check.result.pass) << "trial " << trial << ": the generated motion must be feasible";
    // Inject: over 1 s the left arm is swung across the body (adduction into the torso) or the
    // right elbow is over-extended beyond ARMAR-III's range; minimum-jerk in and out.
    const bool collision = trial % 2 == 0;
    const int first = 200 + 50 * trial, length = 100;
    const int index = collision ? mmmLayout()->at("LS").offset + 2 : mmmLayout()->at("RE").offset;
    const double depth = collision ? -1.2 : 0.9;
    for (int k = first; k < first + length; ++k) {
      const double u = static_cast<double>(k - first) / length, bump = std::pow(std::sin(M_PI * u), 2);
      mmm.frames(k, index) += depth * bump;
    }
    const adapt::AdaptResult r = adapt::adaptMotion(mmm, robot, options(0));
    EXPECT_FALSE(r.input_check.result.pass) << "trial " << trial << ": the injection must fail the check";
    ASSERT_TRUE(r.pass) << "trial " << trial << (r.unresolved.empty() ? std::string() : ": " + r.unresolved.front().message);
    // Path frames well away from the injection are f2's output bit for bit.
    for (int k = 0; k < mmm.frameCount(); ++k) {
      if (k > first - 60 && k < first + length + 60) continue;
      ASSERT_TRUE((r.path.frames.row(k).array() == r.f2_raw.frames.row(k).array()).all()) << "trial " << trial << " frame " << k;
    }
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
