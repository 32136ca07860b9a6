// Stage 3 of `mmmsim adapt` (converters/adapt): stretch re-timing and the keep-mode limit
// smoother. Property tests on seeded random paths, checked sample by sample with the pre-flight
// checker's finite-difference definitions (re-implemented here, independently of the library).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "mmmsim/converters/adapt/limit_smoother.hpp"
#include "mmmsim/converters/adapt/time_parameterization.hpp"
#include "mmmsim/converters/robot_motion.hpp"
#include "mmmsim/scenarios/scenario.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/robot.hpp"

namespace {

using namespace mmmsim::adapt;

constexpr double kPi = 3.14159265358979323846;

/// The checker's velocity, acceleration and JUMP definitions (validate/src/*_check.cpp): the
/// number of (frame, joint) violations, value > limit strictly.
int countViolations(const PathMatrix& q, const std::vector<double>& t_ms, const RateLimits& limits,
                    double jump = 0.5) {
  int violations = 0;
  for (int k = 1; k < q.rows(); ++k) {
    const double dt0 = (t_ms[k] - t_ms[k - 1]) * 1e-3;
    for (int j = 0; j < q.cols(); ++j) {
      if (std::abs(q(k, j) - q(k - 1, j)) / dt0 > limits.velocity[j]) ++violations;
      if (std::abs(q(k, j) - q(k - 1, j)) > jump) ++violations;
      if (k + 1 >= q.rows()) continue;
      const double dt1 = (t_ms[k + 1] - t_ms[k]) * 1e-3;
      const double v0 = (q(k, j) - q(k - 1, j)) / dt0, v1 = (q(k + 1, j) - q(k, j)) / dt1;
      if (std::abs(v1 - v0) / (0.5 * (dt0 + dt1)) > limits.acceleration[j]) ++violations;
    }
  }
  return violations;
}

std::vector<double> regularTimes(int frames, double step_ms, double first_ms = 0) {
  std::vector<double> t(frames);
  for (int k = 0; k < frames; ++k) t[k] = first_ms + k * step_ms;
  return t;
}

/// ARMAR-III's profile: 1 rad/s, 10 rad/s² for every joint.
RateLimits armarLimits(int joints) {
  return RateLimits{Eigen::VectorXd::Constant(joints, 1.0), Eigen::VectorXd::Constant(joints, 10.0)};
}

/// Random sums of sinusoids per joint; peak speeds about `speed` rad/s at the given timing.
PathMatrix randomSmoothPath(std::mt19937_64& rng, int frames, int joints, double step_ms, double speed) {
  std::uniform_real_distribution<double> unit(0, 1);
  PathMatrix q(frames, joints);
  for (int j = 0; j < joints; ++j) {
    const int terms = 1 + static_cast<int>(unit(rng) * 3);
    double offset = unit(rng) * 2 - 1;
    std::vector<double> amp(terms), freq(terms), phase(terms);
    double peak = 0;
    for (int i = 0; i < terms; ++i) {
      freq[i] = 0.2 + 1.5 * unit(rng);  // Hz
      amp[i] = unit(rng) + 0.2;
      phase[i] = 2 * kPi * unit(rng);
      peak += amp[i] * 2 * kPi * freq[i];
    }
    const double gain = speed * (0.3 + 0.7 * unit(rng)) / peak;
    for (int k = 0; k < frames; ++k) {
      const double t_s = k * step_ms * 1e-3;
      double value = offset;
      for (int i = 0; i < terms; ++i) value += gain * amp[i] * std::sin(2 * kPi * freq[i] * t_s + phase[i]);
      q(k, j) = value;
    }
  }
  return q;
}

/// Every output row lies on the input path: joint by joint between the two input samples of one
/// interval, the intervals never going back. Returns the first row that does not (−1: all do).
int firstRowOffPath(const PathMatrix& in, const PathMatrix& out, double tolerance = 1e-12) {
  int k = 0;
  for (int r = 0; r < out.rows(); ++r) {
    bool found = false;
    for (; k + 1 < in.rows(); ++k) {
      bool inside = true;
      for (int j = 0; j < in.cols() && inside; ++j) {
        const double lo = std::min(in(k, j), in(k + 1, j)), hi = std::max(in(k, j), in(k + 1, j));
        inside = out(r, j) >= lo - tolerance && out(r, j) <= hi + tolerance;
      }
      if (inside) {
        found = true;
        break;
      }
    }
    if (!found) return r;
  }
  return -1;
}

/// Largest distance (Euclidean, joint space) from an output row to the input's polyline, searching
/// forward from the previous row's segment (a window of segments, the path never goes back).
double maxDistanceToPolyline(const PathMatrix& in, const PathMatrix& out) {
  double worst = 0;
  int k_start = 0;
  for (int r = 0; r < out.rows(); ++r) {
    double best = 1e300;
    int best_k = k_start;
    for (int k = k_start; k + 1 < in.rows() && k < k_start + 50; ++k) {
      const Eigen::VectorXd a = in.row(k).transpose(), b = in.row(k + 1).transpose(), p = out.row(r).transpose();
      const Eigen::VectorXd ab = b - a;
      const double len2 = ab.squaredNorm();
      const double w = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d = (a + w * ab - p).norm();
      if (d < best) best = d, best_k = k;
    }
    worst = std::max(worst, best);
    k_start = best_k;
  }
  return worst;
}

/// Closed-form rest-to-rest time of a straight move of D under v and a.
double restToRestTime(double distance, double v, double a) {
  return distance <= v * v / a ? 2 * std::sqrt(distance / a) : distance / v + v / a;
}

// ---------------------------------------------------------------------------------------------
// Stretch

TEST(AdaptRetime, PathWithinLimitsComesBackUnchanged) {
  for (int seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(seed);
    const int joints = 5 + 5 * seed;
    // Peak speed 0.5 rad/s; slow frequencies keep the accelerations far below 10 rad/s².
    const PathMatrix q = randomSmoothPath(rng, 400, joints, 10.0, 0.5);
    const std::vector<double> t = regularTimes(400, 10.0, 1234.5);
    ASSERT_EQ(countViolations(q, t, armarLimits(joints)), 0);
    RetimeReport report;
    const TimedPath out = retimeStretch(q, t, armarLimits(joints), RetimeOptions{}, &report);
    EXPECT_FALSE(report.retimed);
    EXPECT_EQ(report.stretch, 1.0);
    EXPECT_TRUE(out.q == q);
    EXPECT_EQ(out.timestamps_ms, t);
    for (double s : report.segment_stretch) EXPECT_EQ(s, 1.0);
    for (size_t k = 0; k < out.path_s.size(); ++k) EXPECT_EQ(out.path_s[k], static_cast<double>(k));
  }
}

TEST(AdaptRetime, SingleJointMoveIsTimeOptimalWithinFivePercent) {
  struct Case {
    double distance, step_ms;
    int frames;
  };
  // Long move (cruising at v: T = D/v + v/a) and short move (never reaching v: T = 2√(D/a)),
  // both sampled too fast by far (input durations 0.3 s and 0.04 s).
  for (const Case c : {Case{1.0, 10.0, 31}, Case{0.05, 1.0, 41}, Case{2.5, 5.0, 101}}) {
    PathMatrix q(c.frames, 1);
    for (int k = 0; k < c.frames; ++k) q(k, 0) = 0.5 * c.distance * (1 - std::cos(kPi * k / (c.frames - 1)));
    const std::vector<double> t = regularTimes(c.frames, c.step_ms);
    for (double fraction : {1.0, 0.95}) {
      RetimeOptions options;
      options.limit_fraction = fraction;
      RetimeReport report;
      const TimedPath out = retimeStretch(q, t, armarLimits(1), options, &report);
      ASSERT_TRUE(report.retimed);
      EXPECT_EQ(countViolations(out.q, out.timestamps_ms, armarLimits(1)), 0);
      const double f = report.limit_fraction_used;
      const double optimum_planned = restToRestTime(c.distance, f * 1.0, f * 10.0);
      const double optimum_full = restToRestTime(c.distance, 1.0, 10.0);
      EXPECT_LE(report.output_duration_s, 1.05 * optimum_planned) << "D " << c.distance << " fraction " << f;
      EXPECT_GE(report.output_duration_s, optimum_full - 2 * c.step_ms * 1e-3) << "D " << c.distance;
      EXPECT_NEAR(out.q(0, 0), 0.0, 1e-15);
      EXPECT_NEAR(out.q(out.q.rows() - 1, 0), c.distance, 1e-12);
    }
  }
}

TEST(AdaptRetime, StepIsRetimedNearTheClosedFormAndPassesJump) {
  // 50 frames at 0, then 50 at 1 rad: a JUMP of 1 rad between two frames. The path through the
  // samples is one monotone move of 1 rad, so the move itself takes ≈ 1.1 s (plus the holds).
  const int frames = 100;
  PathMatrix q = PathMatrix::Zero(frames, 2);
  for (int k = frames / 2; k < frames; ++k) q(k, 0) = 1.0;
  for (int k = 0; k < frames; ++k) q(k, 1) = 0.3;  // a joint that holds still
  const std::vector<double> t = regularTimes(frames, 10.0);
  RetimeReport report;
  const TimedPath out = retimeStretch(q, t, armarLimits(2), RetimeOptions{}, &report);
  EXPECT_EQ(countViolations(out.q, out.timestamps_ms, armarLimits(2)), 0);
  const double f = report.limit_fraction_used;
  const double expected = 0.98 + restToRestTime(1.0, f, 10 * f);  // 2 × 49 frames of hold + the move
  EXPECT_LE(report.output_duration_s, 1.05 * expected);
  EXPECT_GE(report.output_duration_s, 0.98 + restToRestTime(1.0, 1.0, 10.0) - 0.02);
  EXPECT_EQ(firstRowOffPath(q, out.q), -1);
  for (int k = 0; k < out.q.rows(); ++k) EXPECT_EQ(out.q(k, 1), 0.3);
}

TEST(AdaptRetime, RandomPathsMeetEveryLimitOnThePathNeverFaster) {
  const int joint_counts[] = {5, 9, 14, 20, 27, 27};
  for (int seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(100 + seed);
    const int joints = joint_counts[seed - 1];
    const int frames = 300 + 100 * seed;
    const double step_ms = seed % 2 ? 10.0 : 8.0;
    const PathMatrix q = randomSmoothPath(rng, frames, joints, step_ms, 1.0 + 0.5 * seed);
    const std::vector<double> t = regularTimes(frames, step_ms, 40.0);
    RateLimits limits = armarLimits(joints);
    limits.velocity[0] = 0.5;  // one slower joint (a platform slide, m/s)
    limits.acceleration[0] = 3.0;
    ASSERT_GT(countViolations(q, t, limits), 0) << "seed " << seed << ": the input should need re-timing";
    RetimeOptions options;
    options.segment_s = 0.7;
    RetimeReport report;
    const TimedPath out = retimeStretch(q, t, limits, options, &report);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_TRUE(report.retimed);
    EXPECT_EQ(countViolations(out.q, out.timestamps_ms, limits), 0);
    ASSERT_EQ(out.q.rows(), static_cast<int>(out.timestamps_ms.size()));
    ASSERT_EQ(out.q.rows(), report.output_frames);
    for (size_t k = 0; k < out.timestamps_ms.size(); ++k)
      ASSERT_DOUBLE_EQ(out.timestamps_ms[k], 40.0 + k * step_ms);
    EXPECT_EQ(firstRowOffPath(q, out.q), -1);
    // path_s: where on the input path each output frame lies, from 0 to N − 1, never going back.
    ASSERT_EQ(out.path_s.size(), out.timestamps_ms.size());
    EXPECT_EQ(out.path_s.front(), 0.0);
    EXPECT_EQ(out.path_s.back(), frames - 1.0);
    for (size_t k = 1; k < out.path_s.size(); ++k) ASSERT_GE(out.path_s[k], out.path_s[k - 1]);
    // Off the straight chords between frames by no more than a smooth curve sags over one frame
    // (measured 0.2–0.7 mrad over 5–27 joints stepping up to ~0.03 rad per frame).
    EXPECT_LT(maxDistanceToPolyline(q, out.q), 1e-3);
    EXPECT_TRUE(out.q.row(0) == q.row(0));
    EXPECT_TRUE(out.q.row(out.q.rows() - 1) == q.row(frames - 1));
    EXPECT_GE(report.output_duration_s, report.input_duration_s);
    EXPECT_GE(report.stretch, 1.0);
    EXPECT_NEAR(report.stretch, report.output_duration_s / report.input_duration_s, 1e-12);
    EXPECT_NEAR(report.output_duration_s, (out.q.rows() - 1) * step_ms * 1e-3, 1e-9);
    // Segments: never faster than the input anywhere; the output time adds up.
    const int segments = static_cast<int>(std::ceil(report.input_duration_s / 0.7 - 1e-9));
    ASSERT_EQ(static_cast<int>(report.segment_stretch.size()), segments);
    double total = 0;
    for (int s = 0; s < segments; ++s) {
      EXPECT_GE(report.segment_stretch[s], 1.0 - 1e-9) << "segment " << s;
      const double length = std::min(report.input_duration_s, (s + 1) * 0.7) - s * 0.7;
      total += report.segment_stretch[s] * length;
    }
    EXPECT_NEAR(total, report.output_duration_s, 1e-6);
  }
}

TEST(AdaptRetime, IrregularTimestampsWithinLimitsAreRegularised) {
  std::mt19937_64 rng(7);
  const PathMatrix q = randomSmoothPath(rng, 200, 6, 10.0, 0.4);
  std::vector<double> t = regularTimes(200, 10.0);
  for (int k = 100; k < 200; ++k) t[k] += 5.0;  // one 15 ms step: TIMESTAMP would fail
  RetimeReport report;
  const TimedPath out = retimeStretch(q, t, armarLimits(6), RetimeOptions{}, &report);
  EXPECT_TRUE(report.retimed);
  EXPECT_EQ(countViolations(out.q, out.timestamps_ms, armarLimits(6)), 0);
  for (size_t k = 1; k < out.timestamps_ms.size(); ++k)
    EXPECT_NEAR(out.timestamps_ms[k] - out.timestamps_ms[k - 1], 10.0, 1e-9);
  EXPECT_GE(report.output_duration_s, report.input_duration_s - 1e-9);
}

TEST(AdaptRetime, BadArgumentsThrowInvalidArgument) {
  const PathMatrix q = PathMatrix::Zero(10, 3);
  const std::vector<double> t = regularTimes(10, 10.0);
  EXPECT_THROW(retimeStretch(q, regularTimes(9, 10.0), armarLimits(3), {}), std::invalid_argument);
  EXPECT_THROW(retimeStretch(q, t, armarLimits(2), {}), std::invalid_argument);
  std::vector<double> back = t;
  back[5] = back[4];
  EXPECT_THROW(retimeStretch(q, back, armarLimits(3), {}), std::invalid_argument);
  RateLimits zero = armarLimits(3);
  zero.acceleration[1] = 0;
  EXPECT_THROW(retimeStretch(q, t, zero, {}), std::invalid_argument);
  PathMatrix nan = q;
  nan(3, 1) = std::nan("");
  EXPECT_THROW(retimeStretch(nan, t, armarLimits(3), {}), std::invalid_argument);
  RetimeOptions bad;
  bad.limit_fraction = 1.5;
  EXPECT_THROW(retimeStretch(q, t, armarLimits(3), bad), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Keep

Eigen::VectorXd constant(int n, double v) { return Eigen::VectorXd::Constant(n, v); }

TEST(AdaptSmooth, PathWithinLimitsComesBackIdentical) {
  std::mt19937_64 rng(11);
  const PathMatrix q = randomSmoothPath(rng, 500, 12, 10.0, 0.5);
  const std::vector<double> t = regularTimes(500, 10.0);
  SmoothReport report;
  const PathMatrix out = smoothKeep(q, t, armarLimits(12), constant(12, -5), constant(12, 5), {}, &report);
  EXPECT_FALSE(report.changed);
  EXPECT_TRUE(out == q);
  EXPECT_EQ(report.iterations, 0);
  for (double d : report.max_deviation) EXPECT_EQ(d, 0.0);
}

TEST(AdaptSmooth, RandomViolatingPathsMeetEveryLimitWithinBounds) {
  for (int seed = 1; seed <= 5; ++seed) {
    std::mt19937_64 rng(200 + seed);
    const int joints = 5 + 5 * seed;
    const int frames = 400 + 150 * seed;
    const double step_ms = seed % 2 ? 10.0 : 12.0;
    PathMatrix q = randomSmoothPath(rng, frames, joints, step_ms, 1.0 + 0.4 * seed);
    // Noise on a few joints (acceleration spikes), a jump on one.
    std::normal_distribution<double> noise(0, 0.003);
    for (int j = 0; j < joints; j += 3)
      for (int k = 0; k < frames; ++k) q(k, j) += noise(rng);
    for (int k = frames / 2; k < frames; ++k) q(k, 1) += 0.6;
    std::vector<double> t = regularTimes(frames, step_ms);
    for (int k = 1; k < frames; ++k) t[k] += 0.004 * step_ms * std::sin(0.37 * k);  // within TIMESTAMP's 1 %
    const Eigen::VectorXd lower = constant(joints, -0.8), upper = constant(joints, 0.9);
    SmoothReport report;
    const PathMatrix out = smoothKeep(q, t, armarLimits(joints), lower, upper, {}, &report);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_TRUE(report.changed);
    EXPECT_EQ(countViolations(out, t, armarLimits(joints)), 0);
    ASSERT_TRUE(out.allFinite());
    for (int j = 0; j < joints; ++j) {
      EXPECT_GE(out.col(j).minCoeff(), lower[j]);
      EXPECT_LE(out.col(j).maxCoeff(), upper[j]);
      const double max_dev = (out.col(j) - q.col(j)).cwiseAbs().maxCoeff();
      EXPECT_NEAR(report.max_deviation[j], max_dev, 1e-15);
      EXPECT_LE(report.rms_deviation[j], max_dev + 1e-15);
      // A joint that already met the limits is returned bit for bit.
      if (report.joint_iterations[j] == 0) {
        EXPECT_TRUE(out.col(j) == q.col(j)) << "joint " << j;
      }
    }
  }
}

/// Dykstra's alternating projections onto the slabs l ≤ aᵀy ≤ u (an independent way to the same
/// Euclidean projection the smoother computes), for small problems.
std::vector<double> dykstraProjection(const std::vector<double>& q, double step_bound, double accel_bound, double lo,
                                      double hi) {
  const int n = static_cast<int>(q.size());
  struct Slab {
    std::vector<int> idx;
    std::vector<double> a;
    double lo, hi;
  };
  std::vector<Slab> slabs;
  for (int k = 0; k < n; ++k) slabs.push_back({{k}, {1.0}, lo, hi});
  for (int k = 0; k + 1 < n; ++k) slabs.push_back({{k, k + 1}, {-1.0, 1.0}, -step_bound, step_bound});
  for (int k = 0; k + 2 < n; ++k) slabs.push_back({{k, k + 1, k + 2}, {1.0, -2.0, 1.0}, -accel_bound, accel_bound});
  std::vector<double> y = q;
  std::vector<std::vector<double>> correction(slabs.size(), std::vector<double>(n, 0.0));
  for (int cycle = 0; cycle < 200000; ++cycle) {
    for (size_t s = 0; s < slabs.size(); ++s) {
      const Slab& slab = slabs[s];
      std::vector<double>& p = correction[s];
      std::vector<double> x = y;
      for (int i : slab.idx) x[i] += p[i];
      double dot = 0, norm2 = 0;
      for (size_t m = 0; m < slab.idx.size(); ++m) {
        dot += slab.a[m] * x[slab.idx[m]];
        norm2 += slab.a[m] * slab.a[m];
      }
      const double target = std::clamp(dot, slab.lo, slab.hi);
      std::vector<double> projected = x;
      for (size_t m = 0; m < slab.idx.size(); ++m) projected[slab.idx[m]] += (target - dot) / norm2 * slab.a[m];
      for (int i : slab.idx) p[i] = x[i] - projected[i];
      y = projected;
    }
  }
  return y;
}

TEST(AdaptSmooth, SmallCaseMatchesAnIndependentProjection) {
  // 14 frames at 100 Hz: a bump that is too sharp, partly above the upper bound.
  std::vector<double> q = {0, 0, 0.002, 0.01, 0.03, 0.05, 0.06, 0.058, 0.04, 0.02, 0.006, 0.001, 0, 0};
  const int n = static_cast<int>(q.size());
  PathMatrix path(n, 1);
  for (int k = 0; k < n; ++k) path(k, 0) = q[k];
  const std::vector<double> t = regularTimes(n, 10.0);
  SmoothOptions options;
  options.tolerance = 1e-8;
  SmoothReport report;
  const PathMatrix out = smoothKeep(path, t, armarLimits(1), constant(1, -1), constant(1, 0.045), options, &report);
  ASSERT_TRUE(report.changed);
  EXPECT_TRUE(report.converged);
  const double f = options.limit_fraction;
  const std::vector<double> reference = dykstraProjection(q, f * 0.01, f * 0.001, -1, 0.045);
  double loss = 0, loss_reference = 0, max_difference = 0;
  for (int k = 0; k < n; ++k) {
    loss += (out(k, 0) - q[k]) * (out(k, 0) - q[k]);
    loss_reference += (reference[k] - q[k]) * (reference[k] - q[k]);
    max_difference = std::max(max_difference, std::abs(out(k, 0) - reference[k]));
  }
  EXPECT_LT(max_difference, 1e-3 * report.max_deviation[0]) << "loss " << loss << " reference " << loss_reference;
  EXPECT_NEAR(loss, loss_reference, 1e-3 * loss_reference);
  EXPECT_EQ(countViolations(out, t, armarLimits(1)), 0);
}

TEST(AdaptSmooth, UnboundedJointsAndOneSidedBounds) {
  std::mt19937_64 rng(31);
  const int joints = 4, frames = 600;
  const PathMatrix q = randomSmoothPath(rng, frames, joints, 10.0, 2.5);
  const std::vector<double> t = regularTimes(frames, 10.0);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd lower(joints), upper(joints);
  lower << -inf, -inf, -0.2, -inf;
  upper << inf, 0.3, inf, inf;
  SmoothReport report;
  const PathMatrix out = smoothKeep(q, t, armarLimits(joints), lower, upper, {}, &report);
  EXPECT_EQ(countViolations(out, t, armarLimits(joints)), 0);
  EXPECT_LE(out.col(1).maxCoeff(), 0.3);
  EXPECT_GE(out.col(2).minCoeff(), -0.2);
  EXPECT_TRUE(report.converged);
}

TEST(AdaptSmooth, RandomSmallCasesMatchAnIndependentProjection) {
  for (int seed = 1; seed <= 2; ++seed) {
    std::mt19937_64 rng(300 + seed);
    std::normal_distribution<double> step(0, 0.012);
    const int n = 16;
    std::vector<double> q(n);
    PathMatrix path(n, 1);
    for (int k = 0; k < n; ++k) {
      q[k] = k == 0 ? 0.0 : q[k - 1] + step(rng);
      path(k, 0) = q[k];
    }
    const std::vector<double> t = regularTimes(n, 10.0);
    SmoothOptions options;
    options.tolerance = 1e-8;
    SmoothReport report;
    const PathMatrix out = smoothKeep(path, t, armarLimits(1), constant(1, -0.02), constant(1, 0.02), options, &report);
    ASSERT_TRUE(report.changed) << seed;
    const double f = options.limit_fraction;
    const std::vector<double> reference = dykstraProjection(q, f * 0.01, f * 0.001, -0.02, 0.02);
    double max_difference = 0;
    for (int k = 0; k < n; ++k) max_difference = std::max(max_difference, std::abs(out(k, 0) - reference[k]));
    EXPECT_LT(max_difference, 1e-3 * report.max_deviation[0]) << "seed " << seed;
    EXPECT_EQ(countViolations(out, t, armarLimits(1)), 0);
  }
}

TEST(AdaptSmooth, HugeJumpsAreAbsorbed) {
  // A jump of D rad in the middle of 0.5 s: the least-squares answer holds about D/2 throughout.
  for (double distance : {3.0, 30.0, 100.0}) {
    PathMatrix q = PathMatrix::Zero(50, 1);
    for (int k = 25; k < 50; ++k) q(k, 0) = distance;
    const std::vector<double> t = regularTimes(50, 10.0);
    SmoothReport report;
    const PathMatrix out = smoothKeep(q, t, armarLimits(1), constant(1, -200), constant(1, 200), {}, &report);
    EXPECT_EQ(countViolations(out, t, armarLimits(1)), 0) << distance;
    EXPECT_NEAR(report.max_deviation[0], 0.5 * distance, 0.5) << distance;
  }
}

TEST(AdaptSmooth, BadArgumentsThrowInvalidArgument) {
  const PathMatrix q = PathMatrix::Zero(10, 3);
  const std::vector<double> t = regularTimes(10, 10.0);
  EXPECT_THROW(smoothKeep(q, t, armarLimits(3), constant(2, -1), constant(3, 1), {}), std::invalid_argument);
  EXPECT_THROW(smoothKeep(q, t, armarLimits(3), constant(3, 1), constant(3, -1), {}), std::invalid_argument);
  EXPECT_THROW(smoothKeep(q, regularTimes(11, 10.0), armarLimits(3), constant(3, -1), constant(3, 1), {}),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The checker's four passing ARMAR-III scenarios (scenarios/data): both modes return them as they are.

TEST(AdaptTiming, PassingScenariosComeBackIdenticalWithStretchOne) {
  const auto robot = mmmsim::validate::robotByName("armar3");
  for (const char* name : {"wave", "reach_forward", "point", "bow"}) {
    SCOPED_TRACE(name);
    const auto path = std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/" + name + ".json";
    const mmmsim::scenarios::Scenario scenario = mmmsim::scenarios::loadScenario(path, mmmsim::mmmLayout());
    ASSERT_TRUE(scenario.expect.pass);
    const mmmsim::Motion motion = mmmsim::converters::motionOnRobot(
        mmmsim::scenarios::scenarioMotion(scenario, mmmsim::mmmLayout()), robot->layout,
        robot->description ? &*robot->description : nullptr, robot->name);
    mmmsim::validate::RobotCheckSettings settings;
    settings.options = scenario.options;
    const mmmsim::validate::RobotCheck checked = mmmsim::validate::checkOnRobot(robot, motion, settings);
    ASSERT_TRUE(checked.result.pass);
    const mmmsim::validate::Trajectory& trajectory = checked.trajectory;
    const mmmsim::validate::Limits& limits = checked.limits;
    const int joints = trajectory.jointCount();
    RateLimits rates{Eigen::VectorXd(joints), Eigen::VectorXd(joints)};
    Eigen::VectorXd lower(joints), upper(joints);
    for (int j = 0; j < joints; ++j) {
      const mmmsim::validate::JointLimit& l = limits.joint[j];
      rates.velocity[j] = l.velocity;
      rates.acceleration[j] = l.acceleration;
      const double margin = l.margin.value_or(checked.options.limit_margin_rad);
      lower[j] = l.lo + margin;
      upper[j] = l.hi - margin;
    }
    const PathMatrix q = trajectory.q;
    RetimeReport retime;
    const TimedPath stretched = retimeStretch(q, trajectory.timestamps_ms, rates, RetimeOptions{}, &retime);
    EXPECT_FALSE(retime.retimed);
    EXPECT_EQ(retime.stretch, 1.0);
    EXPECT_TRUE(stretched.q == q);
    EXPECT_EQ(stretched.timestamps_ms, trajectory.timestamps_ms);
    SmoothReport smooth;
    const PathMatrix kept = smoothKeep(q, trajectory.timestamps_ms, rates, lower, upper, SmoothOptions{}, &smooth);
    EXPECT_FALSE(smooth.changed);
    EXPECT_TRUE(kept == q);
  }
}

}  // namespace

namespace {

TEST(AdaptStretchUniformly, SlowsThePathEverywhereByTheFactor) {
  // A random smooth path at 100 Hz: ×2 doubles the duration and halves every velocity (finite
  // differences on the output grid against the same on the input), ends on the input's samples.
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> amp(-1.0, 1.0);
  const int n = 120, nj = 4;
  PathMatrix q(n, nj);
  std::vector<double> t_ms(n);
  for (int k = 0; k < n; ++k) t_ms[k] = 10.0 * k;
  for (int j = 0; j < nj; ++j) {
    const double a = amp(rng), b = amp(rng), w = 2 + 3 * std::abs(amp(rng));
    for (int k = 0; k < n; ++k) q(k, j) = a * std::sin(w * k * 0.01) + b * std::cos(0.5 * w * k * 0.01);
  }
  for (const double factor : {1.0, 2.0, 3.7}) {
    SCOPED_TRACE(factor);
    const TimedPath slow = stretchUniformly(q, t_ms, factor);
    const int m = static_cast<int>(slow.q.rows());
    EXPECT_NEAR((slow.timestamps_ms.back() - slow.timestamps_ms.front()) / (t_ms.back() - t_ms.front()), factor, 10.0 / (t_ms.back() - t_ms.front()));
    EXPECT_EQ(slow.timestamps_ms.front(), t_ms.front());
    EXPECT_DOUBLE_EQ(slow.timestamps_ms[1] - slow.timestamps_ms[0], 10.0);
    EXPECT_EQ(slow.q.row(0), q.row(0));
    EXPECT_EQ(slow.q.row(m - 1), q.row(n - 1));
    double peak_in = 0, peak_out = 0;
    for (int k = 1; k < n; ++k) peak_in = std::max(peak_in, (q.row(k) - q.row(k - 1)).cwiseAbs().maxCoeff() / 0.01);
    for (int k = 1; k < m; ++k) peak_out = std::max(peak_out, (slow.q.row(k) - slow.q.row(k - 1)).cwiseAbs().maxCoeff() / 0.01);
    EXPECT_NEAR(peak_out * factor / peak_in, 1.0, 0.03);
    for (double s : slow.path_s) EXPECT_TRUE(s >= 0 && s <= n - 1);
  }
  EXPECT_THROW(stretchUniformly(q, t_ms, 0.5), std::invalid_argument);
  EXPECT_THROW(stretchUniformly(q, t_ms, std::nan("")), std::invalid_argument);
  std::vector<double> bad = t_ms;
  bad[5] = bad[4];
  EXPECT_THROW(stretchUniformly(q, bad, 2.0), std::invalid_argument);
}

}  // namespace
