// The capture-noise filter of `mmmsim adapt` (converters/adapt/capture_filter.hpp): the zero-phase
// Butterworth's documented response, pass and stop bands on random sinusoids, zero phase, rotations
// through ±π, noise reduction, filter off = bit-identical, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <functional>
#include <random>
#include <string>

#include "mmmsim/converters/adapt/capture_filter.hpp"
#include "mmmsim/converters/adapt/euler_quaternion.hpp"
#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"

namespace {

using mmmsim::Motion;
using mmmsim::adapt::filtfilt;
using mmmsim::adapt::filterMmmMotion;
using mmmsim::adapt::FilterOptions;
using mmmsim::adapt::FilterReport;

/// The documented zero-phase magnitude (capture_filter.hpp).
double documentedMagnitude(double f_hz, double cutoff_hz, double rate_hz, int order) {
  const double r = std::tan(M_PI * f_hz / rate_hz) / std::tan(M_PI * cutoff_hz / rate_hz);
  return 1.0 / (1.0 + (std::sqrt(2.0) - 1.0) * std::pow(r, 2 * order));
}

std::vector<double> sinusoid(int n, double rate_hz, double f_hz, double amplitude, double phase) {
  std::vector<double> x(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) x[i] = amplitude * std::sin(2 * M_PI * f_hz * i / rate_hz + phase);
  return x;
}

/// Least-squares amplitude of the in-phase (sin) and quadrature (cos) parts of y at f over [lo, hi).
std::pair<double, double> fitSinCos(const std::vector<double>& y, double rate_hz, double f_hz, int lo, int hi) {
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (int i = lo; i < hi; ++i) {
    const double s = std::sin(2 * M_PI * f_hz * i / rate_hz), c = std::cos(2 * M_PI * f_hz * i / rate_hz);
    ss += s * s, sc += s * c, cc += c * c, ys += y[i] * s, yc += y[i] * c;
  }
  const double det = ss * cc - sc * sc;
  return {(ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det};
}

template <class E>
std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

TEST(AdaptFilter, ResponseMatchesTheDocumentedZeroPhaseMagnitudeAndHasNoPhase) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> rate(50, 240), frac(0.02, 0.3);
  for (int order = 1; order <= 4; ++order) {
    for (int trial = 0; trial < 4; ++trial) {
      const double rate_hz = rate(rng), cutoff_hz = frac(rng) * rate_hz;
      const int n = static_cast<int>(20 * rate_hz);
      for (double ratio : {0.25, 0.5, 1.0, 1.5, 2.0, 3.0}) {
        const double f = ratio * cutoff_hz;
        if (f >= 0.45 * rate_hz) continue;
        const std::vector<double> y = filtfilt(sinusoid(n, rate_hz, f, 1.0, 0.0), rate_hz, cutoff_hz, order);
        const auto [in_phase, quadrature] = fitSinCos(y, rate_hz, f, n / 4, 3 * n / 4);
        const double expected = documentedMagnitude(f, cutoff_hz, rate_hz, order);
        EXPECT_NEAR(in_phase, expected, 0.01 * expected + 1e-6) << "order " << order << ", " << rate_hz << " Hz, f/fc " << ratio;
        EXPECT_NEAR(quadrature, 0.0, 1e-6) << "zero phase: order " << order << ", f/fc " << ratio;
        if (ratio == 1.0) {
          EXPECT_NEAR(in_phase, 1.0 / std::sqrt(2.0), 0.01 / std::sqrt(2.0));
        }
      }
    }
  }
}

// Random sums of sinusoids below the pass band edge, plus an offset: passed within 1 % of the sum of
// the amplitudes, away from the first and last 0.5 s. Order 4: every component below 0.5·fc (the
// brief's figure). Order 2 (the default) attenuates 0.5·fc by 2.5 % (documented response), so its
// band for 1 % is below 0.35·fc.
TEST(AdaptFilter, PassesSinusoidsBelowTheCutoffWithinOnePercent) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> rate(50, 240), cutoff(4, 15), unit(0, 1);
  for (int order : {2, 4}) {
    const double band = order == 4 ? 0.5 : 0.35;
    for (int trial = 0; trial < 12; ++trial) {
      const double rate_hz = rate(rng), cutoff_hz = std::min(cutoff(rng), 0.3 * rate_hz);
      const int n = static_cast<int>(8 * rate_hz);
      std::vector<double> x(static_cast<size_t>(n), 0.0);
      double amplitude_sum = 0;
      const double offset = 4 * unit(rng) - 2;
      for (int k = 0; k < 3; ++k) {
        const double f = (0.05 + (band - 0.05) * unit(rng)) * cutoff_hz, a = 0.2 + unit(rng), phase = 2 * M_PI * unit(rng);
        const std::vector<double> s = sinusoid(n, rate_hz, f, a, phase);
        for (int i = 0; i < n; ++i) x[i] += s[i];
        amplitude_sum += a;
      }
      for (double& v : x) v += offset;
      const std::vector<double> y = filtfilt(x, rate_hz, cutoff_hz, order);
      const int edge = static_cast<int>(std::ceil(0.5 * rate_hz));
      double worst = 0;
      for (int i = edge; i < n - edge; ++i) worst = std::max(worst, std::abs(y[i] - x[i]));
      EXPECT_LT(worst, 0.01 * amplitude_sum) << "order " << order << ", " << rate_hz << " Hz, cutoff " << cutoff_hz;
    }
  }
}

// One sinusoid at 3·fc: order 4 leaves < 2 % of it (documented 0.04 %); order 2 leaves the
// documented 2.9 % (< 3 %) and < 2 % from 3.5·fc on. Away from the first and last 0.5 s: odd padding
// keeps the end values, so within a few time constants of an end a fast component survives.
TEST(AdaptFilter, RemovesASinusoidAboveTheCutoff) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> rate(50, 240), cutoff(4, 8), unit(0, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const double rate_hz = rate(rng), cutoff_hz = std::min(cutoff(rng), 0.12 * rate_hz), phase = 2 * M_PI * unit(rng);
    const int n = static_cast<int>(6 * rate_hz), edge = static_cast<int>(std::ceil(0.5 * rate_hz));
    auto residual = [&](double ratio, int order) {
      const std::vector<double> y = filtfilt(sinusoid(n, rate_hz, ratio * cutoff_hz, 1.0, phase), rate_hz, cutoff_hz, order);
      double worst = 0;
      for (int i = edge; i < n - edge; ++i) worst = std::max(worst, std::abs(y[i]));
      return worst;
    };
    EXPECT_LT(residual(3.0, 4), 0.02) << rate_hz << " Hz, cutoff " << cutoff_hz;
    EXPECT_LT(residual(3.0, 2), 0.03) << rate_hz << " Hz, cutoff " << cutoff_hz;
    EXPECT_LT(residual(3.5, 2), 0.02) << rate_hz << " Hz, cutoff " << cutoff_hz;
  }
}

TEST(AdaptFilter, ASymmetricPulseStaysSymmetric) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> width(0.5, 8), unit(0, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 801, centre = 300 + static_cast<int>(200 * unit(rng));
    const double w = width(rng);
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = std::exp(-0.5 * std::pow((i - centre) / w, 2));  // σ = w samples
    const std::vector<double> y = filtfilt(x, 100.0, 6.0, 2);
    const int peak = static_cast<int>(std::max_element(y.begin(), y.end()) - y.begin());
    EXPECT_LE(std::abs(peak - centre), 1) << "width " << w;
    double asymmetry = 0;
    for (int k = 1; k < 250; ++k) asymmetry = std::max(asymmetry, std::abs(y[centre + k] - y[centre - k]));
    EXPECT_LT(asymmetry, 1e-6) << "width " << w;
  }
}

Motion regularMmm(int frames, double rate_hz) {
  Motion m(mmmsim::mmmLayout(), frames);
  for (int f = 0; f < frames; ++f) m.timestamps_ms[f] = 1000.0 * f / rate_hz;
  return m;
}

/// LS follows R0 · Rot(n, θ(t)) with θ oscillating about π, so its X'Z'Y' angles cross ±π. The
/// angles are made continuous (nearest the previous frame); `wrapped` puts them into (−π, π].
struct ShoulderTurn {
  Motion motion;
  std::vector<Eigen::Matrix3d> R_true;
};
ShoulderTurn shoulderTurn(double rate_hz, double seconds, bool wrapped) {
  const int n = static_cast<int>(seconds * rate_hz);
  ShoulderTurn out{regularMmm(n, rate_hz), {}};
  const mmmsim::JointSpec& ls = mmmsim::mmmLayout()->at("LS");
  const Eigen::Matrix3d R0 = mmmsim::composeEuler(mmmsim::kXZY, Eigen::Vector3d(0.3, -0.2, 0.5));
  const Eigen::Vector3d axis = Eigen::Vector3d(0.8, 0.3, 0.5).normalized();
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (int f = 0; f < n; ++f) {
    const double t = f / rate_hz, theta = M_PI + 1.5 * std::sin(2 * M_PI * 0.2 * t);
    const Eigen::Matrix3d R = R0 * Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    std::array<Eigen::Vector3d, 2> candidates = mmmsim::decomposeEuler(mmmsim::kXZY, R).solution;
    const std::array<mmmsim::converters::AngleRange, 3> unlimited{};
    const int pick = mmmsim::converters::chooseBranch<3>(candidates, unlimited, f > 0 ? &previous : nullptr).index;
    previous = candidates[pick];
    EXPECT_GT(std::cos(previous[1]), 0.2) << "the test path must stay away from gimbal lock";
    for (int k = 0; k < 3; ++k) out.motion.frames(f, ls.offset + k) = wrapped ? mmmsim::wrapAngle(previous[k]) : previous[k];
    out.R_true.push_back(R);
  }
  return out;
}

Eigen::Matrix3d lsRotation(const Motion& m, int f) {
  const int o = mmmsim::mmmLayout()->at("LS").offset;
  return mmmsim::composeEuler(mmmsim::kXZY, Eigen::Vector3d(m.frames(f, o), m.frames(f, o + 1), m.frames(f, o + 2)));
}

TEST(AdaptFilter, AShoulderTurningThroughPiStaysContinuousAndUnchanged) {
  const int o = mmmsim::mmmLayout()->at("LS").offset;
  for (bool wrapped : {false, true}) {
    const ShoulderTurn turn = shoulderTurn(100.0, 12.0, wrapped);
    const Motion& in = turn.motion;
    int wraps_in_input = 0;
    for (int f = 1; f < in.frameCount(); ++f)
      for (int k = 0; k < 3; ++k) wraps_in_input += std::abs(in.frames(f, o + k) - in.frames(f - 1, o + k)) > M_PI;
    EXPECT_EQ(wraps_in_input > 0, wrapped) << "the wrapped input wraps, the continuous one does not";
    FilterReport report;
    const Motion out = filterMmmMotion(in, FilterOptions{}, &report);
    double worst_jump = 0, worst_error = 0, worst_class = 0;
    for (int f = 0; f < out.frameCount(); ++f) {
      worst_error = std::max(worst_error, mmmsim::rotationDistance(lsRotation(in, f), lsRotation(out, f)));
      for (int k = 0; k < 3; ++k) {
        // The output keeps the input's 2π representative: a plain difference, not a wrapped one.
        worst_class = std::max(worst_class, std::abs(out.frames(f, o + k) - in.frames(f, o + k)));
        if (f == 0) continue;
        const double step = out.frames(f, o + k) - out.frames(f - 1, o + k);
        worst_jump = std::max(worst_jump, wrapped ? std::abs(mmmsim::wrapAngle(step)) : std::abs(step));
      }
    }
    EXPECT_LT(worst_jump, 0.1) << (wrapped ? "wrapped" : "continuous");
    EXPECT_LT(worst_error, 1e-3) << (wrapped ? "wrapped" : "continuous");
    EXPECT_LT(worst_class, 0.05) << "angles stay in the input's 2π class";
    ASSERT_EQ(report.max_change_per_joint.size(), mmmsim::mmmLayout()->joints().size());
    for (const auto& [name, change] : report.max_change_per_joint) {
      const bool moved = name == "LS";
      if (moved) {
        EXPECT_GT(change, 1e-12);
      } else {
        EXPECT_EQ(change, 0.0) << name << " kept its original angles";
      }
      if (moved) {
        EXPECT_NEAR(change, worst_error, 1e-9);
      }
    }
    EXPECT_TRUE(report.applied);
    EXPECT_EQ(report.frames, in.frameCount());
    EXPECT_GT(report.frames_changed, 0);
  }
}

// White noise of σ 0.05 rad on each LS angle of a 200 Hz capture: the rotation error against the clean
// path drops by ≥ 3× in RMS. (The expected factor is about √((fs/2) / (1.04·fc)): the zero-phase
// order-2 response's noise bandwidth is 1.04·fc; 4.0 here, only 2.8 at 100 Hz.)
TEST(AdaptFilter, ReducesWhiteNoiseOnARotationThreefold) {
  ShoulderTurn turn = shoulderTurn(200.0, 12.0, /*wrapped=*/false);
  const int o = mmmsim::mmmLayout()->at("LS").offset;
  std::mt19937_64 rng(15);
  std::normal_distribution<double> noise(0.0, 0.05);
  Motion noisy = turn.motion;
  for (int f = 0; f < noisy.frameCount(); ++f)
    for (int k = 0; k < 3; ++k) noisy.frames(f, o + k) += noise(rng);
  const Motion out = filterMmmMotion(noisy, FilterOptions{});
  double se_in = 0, se_out = 0;
  for (int f = 0; f < noisy.frameCount(); ++f) {
    se_in += std::pow(mmmsim::rotationDistance(turn.R_true[f], lsRotation(noisy, f)), 2);
    se_out += std::pow(mmmsim::rotationDistance(turn.R_true[f], lsRotation(out, f)), 2);
  }
  const double factor = std::sqrt(se_in / se_out);
  EXPECT_GT(factor, 3.0);
  EXPECT_LT(factor, 5.0) << "more than the noise bandwidth allows: is something else going on?";
}

// Translations and 1-/2-DoF angles are filtered as scalar columns (angles after unwrapping, put back
// into the input's 2π class).
TEST(AdaptFilter, TranslationsAndHingesAreFilteredColumnByColumn) {
  const double rate_hz = 120.0;
  const int n = 600;
  Motion in = regularMmm(n, rate_hz);
  const mmmsim::JointLayout& layout = *mmmsim::mmmLayout();
  std::mt19937_64 rng(16);
  std::normal_distribution<double> noise(0.0, 0.02);
  const int tx = layout.at("tRT").offset, knee = layout.at("LK").offset, elbow = layout.at("RE").offset;
  for (int f = 0; f < n; ++f) {
    const double t = f / rate_hz;
    in.frames(f, tx + 1) = 800.0 * t + 5.0 * std::sin(2 * M_PI * 15 * t);  // walking forward, 15 Hz wobble in mm
    in.frames(f, knee) = mmmsim::wrapAngle(M_PI + 0.4 * std::sin(2 * M_PI * 0.5 * t) + noise(rng));  // wraps at ±π
    in.frames(f, elbow) = 0.3 + noise(rng);
    in.frames(f, elbow + 1) = -0.2 + noise(rng);
  }
  FilterReport report;
  const Motion out = filterMmmMotion(in, FilterOptions{6.0, 2}, &report);
  std::vector<double> y(n);
  for (int f = 0; f < n; ++f) y[f] = in.frames(f, tx + 1);
  const std::vector<double> expected = filtfilt(y, rate_hz, 6.0, 2);
  for (int f = 0; f < n; ++f) ASSERT_NEAR(out.frames(f, tx + 1), expected[f], 1e-9) << f;
  double worst_knee_step = 0, worst_knee_class = 0;
  for (int f = 1; f < n; ++f) {
    worst_knee_step = std::max(worst_knee_step, std::abs(mmmsim::wrapAngle(out.frames(f, knee) - out.frames(f - 1, knee))));
    worst_knee_class = std::max(worst_knee_class, std::abs(out.frames(f, knee) - in.frames(f, knee)));
  }
  EXPECT_LT(worst_knee_step, 0.05);
  EXPECT_LT(worst_knee_class, 0.2) << "the knee stays in the input's 2π class";
  for (const auto& [name, change] : report.max_change_per_joint) {
    if (name == "tRT") {
      EXPECT_GT(change, 3.0) << "the 15 Hz wobble of 5 mm is gone";
    } else if (name == "LK" || name == "RE") {
      EXPECT_GT(change, 0.01) << name;
    } else if (name == "RK" || name == "LS") {
      EXPECT_LT(change, 1e-12) << name;
    }
  }
  EXPECT_GE(report.pad_frames, 9);
  EXPECT_NEAR(report.sample_rate_hz, rate_hz, 1e-9);
}

TEST(AdaptFilter, CutoffZeroIsBitIdentical) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> value(-4, 4);
  for (int frames : {1, 3, 500}) {
    Motion in = regularMmm(frames, 100.0);
    for (int f = 0; f < frames; ++f)
      for (int i = 0; i < in.dof(); ++i) in.frames(f, i) = value(rng);
    if (frames == 3) in.timestamps_ms = {0.0, 10.0, 37.0};  // irregular: the filter is off, so no error
    FilterReport report;
    const Motion out = filterMmmMotion(in, FilterOptions{0.0, 2}, &report);
    ASSERT_EQ(out.frames.rows(), in.frames.rows());
    EXPECT_EQ(std::memcmp(out.frames.data(), in.frames.data(), sizeof(double) * in.frames.size()), 0);
    EXPECT_EQ(out.timestamps_ms, in.timestamps_ms);
    EXPECT_EQ(out.layout, in.layout);
    EXPECT_FALSE(report.applied);
    EXPECT_EQ(report.frames_changed, 0);
  }
}

TEST(AdaptFilter, BadInputAndOptionsThrowWithTheNumbers) {
  Motion m = regularMmm(200, 100.0);
  Motion irregular = m;
  for (int f = 51; f < 200; ++f) irregular.timestamps_ms[f] += 3.0;  // one step of 13 ms
  const std::string irregular_msg = messageOf<mmmsim::InputError>([&] { filterMmmMotion(irregular, {}); });
  EXPECT_NE(irregular_msg.find("median step 10 ms"), std::string::npos) << irregular_msg;
  EXPECT_NE(irregular_msg.find("worst step 13 ms"), std::string::npos) << irregular_msg;

  const Motion short_motion = regularMmm(9, 100.0);
  const std::string short_msg = messageOf<mmmsim::InputError>([&] { filterMmmMotion(short_motion, FilterOptions{6.0, 2}); });
  EXPECT_NE(short_msg.find("9 frames"), std::string::npos) << short_msg;
  EXPECT_NE(short_msg.find("at least 10"), std::string::npos) << short_msg;
  EXPECT_NO_THROW(filterMmmMotion(regularMmm(10, 100.0), FilterOptions{6.0, 2}));

  const std::string nyquist_msg = messageOf<mmmsim::UsageError>([&] { filterMmmMotion(m, FilterOptions{60.0, 2}); });
  EXPECT_NE(nyquist_msg.find("60 Hz"), std::string::npos) << nyquist_msg;
  EXPECT_NE(nyquist_msg.find("Nyquist frequency 50 Hz"), std::string::npos) << nyquist_msg;
  EXPECT_THROW(filterMmmMotion(m, FilterOptions{50.0, 2}), mmmsim::UsageError);
  EXPECT_THROW(filterMmmMotion(m, FilterOptions{-1.0, 2}), mmmsim::UsageError);
  EXPECT_THROW(filterMmmMotion(m, FilterOptions{std::nan(""), 2}), mmmsim::UsageError);
  EXPECT_THROW(filterMmmMotion(m, FilterOptions{6.0, 0}), mmmsim::UsageError);

  Motion with_nan = m;
  with_nan.frames(17, 22) = std::nan("");
  const std::string nan_msg = messageOf<mmmsim::InputError>([&] { filterMmmMotion(with_nan, {}); });
  EXPECT_NE(nan_msg.find("frame 17"), std::string::npos) << nan_msg;
  EXPECT_NE(nan_msg.find("LSz_joint"), std::string::npos) << nan_msg;

  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(filtfilt(x, 100.0, 50.0, 2), std::invalid_argument);
  EXPECT_THROW(filtfilt(std::vector<double>(9, 1.0), 100.0, 6.0, 2), std::invalid_argument);
  EXPECT_NO_THROW(filtfilt(std::vector<double>(10, 1.0), 100.0, 6.0, 2));
}

// 1 Hz at 1000 Hz (poles very near z = 1): a constant, a ramp and a slow sinusoid come through.
TEST(AdaptFilter, StaysAccurateAtALowCutoffToRateRatio) {
  const double rate_hz = 1000.0, cutoff_hz = 1.0;
  const int n = 20000;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = 3.0 + 0.002 * i;
  std::vector<double> y = filtfilt(x, rate_hz, cutoff_hz, 4);
  double worst = 0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(y[i] - x[i]));
  // The start-up transient (≈ slope × group delay = 0.8 here) has decayed to 1e-4 where the data
  // begin; with scipy's default 15 frames of padding the error at the ends would be 0.7.
  EXPECT_LT(worst, 1e-4) << "odd padding over the settling time passes a ramp up to the ends";
  y = filtfilt(sinusoid(n, rate_hz, 0.2, 1.0, 0.0), rate_hz, cutoff_hz, 4);
  const auto [in_phase, quadrature] = fitSinCos(y, rate_hz, 0.2, n / 4, 3 * n / 4);
  EXPECT_NEAR(in_phase, documentedMagnitude(0.2, cutoff_hz, rate_hz, 4), 1e-4);
  EXPECT_NEAR(quadrature, 0.0, 1e-6);
}

// The batched X'Z'Y' kernels against core's composeEuler / decomposeEuler.
TEST(AdaptFilter, QuaternionColumnsMatchCoresEulerFunctions) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> wide(-7, 7), unit(0, 1);
  const int n = 2000;
  std::vector<double> a(n), b(n), c(n);
  for (int i = 0; i < n; ++i) {
    a[i] = wide(rng), b[i] = wide(rng), c[i] = wide(rng);
    if (i % 10 == 0) b[i] = (i % 20 == 0 ? 1 : -1) * (M_PI / 2 - std::pow(10.0, -8 * unit(rng)));  // at and near lock
  }
  mmmsim::adapt::QuaternionColumns q;
  std::vector<double> scratch, alpha(n), beta(n), gamma(n);
  mmmsim::adapt::xzyToQuaternions(a.data(), b.data(), c.data(), n, q, scratch);
  mmmsim::adapt::quaternionsToXzy(q, alpha.data(), beta.data(), gamma.data(), scratch);
  int near_lock = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Quaterniond qi(q.w[i], q.x[i], q.y[i], q.z[i]);
    const Eigen::Matrix3d R = mmmsim::composeEuler(mmmsim::kXZY, Eigen::Vector3d(a[i], b[i], c[i]));
    ASSERT_NEAR(qi.norm(), 1.0, 1e-14);
    ASSERT_LT((qi.toRotationMatrix() - R).cwiseAbs().maxCoeff(), 1e-14) << i;
    const mmmsim::EulerSolutions core = mmmsim::decomposeEuler(mmmsim::kXZY, R);
    if (std::isnan(alpha[i])) {
      ++near_lock;
      EXPECT_LT(std::abs(std::cos(core.solution[0][1])), 1.01e-3) << "NaN only near gimbal lock";
      continue;
    }
    const Eigen::Vector3d mine(alpha[i], beta[i], gamma[i]);
    const Eigen::Vector3d other(alpha[i] + M_PI, M_PI - beta[i], gamma[i] + M_PI);
    // γ = atan2(R02, R00) loses digits ∝ 1/cos β (hence the NaN below 1e-3); α and γ alone are
    // ill-conditioned near lock in both implementations.
    const double tolerance = 1e-13 + 1e-15 / std::cos(mine[1]);
    EXPECT_LT(mmmsim::rotationDistance(mmmsim::composeEuler(mmmsim::kXZY, mine), R), tolerance) << i;
    EXPECT_LT(mmmsim::rotationDistance(mmmsim::composeEuler(mmmsim::kXZY, other), R), tolerance) << i;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(mmmsim::wrapAngle(mine[k] - core.solution[0][k]), 0.0, tolerance) << i << " angle " << k;
      EXPECT_NEAR(mmmsim::wrapAngle(other[k] - core.solution[1][k]), 0.0, tolerance) << i << " angle " << k;
    }
  }
  EXPECT_GE(near_lock, n / 10 / 2) << "the exact-lock frames at least";
}

// Near and at gimbal lock (β = π/2) the filter still returns the filtered rotation; a joint held
// exactly at lock keeps its original angles (its rotation does not change).
TEST(AdaptFilter, HandlesGimbalLock) {
  const double rate_hz = 100.0;
  const int n = 800;
  Motion in = regularMmm(n, rate_hz);
  const int ls = mmmsim::mmmLayout()->at("LS").offset, rs = mmmsim::mmmLayout()->at("RS").offset;
  std::mt19937_64 rng(19);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::vector<Eigen::Matrix3d> R_clean(n);
  for (int f = 0; f < n; ++f) {
    const double t = f / rate_hz;
    const Eigen::Vector3d clean(0.4 * std::sin(2 * M_PI * 0.3 * t), M_PI / 2 - 0.05 * std::cos(2 * M_PI * 0.2 * t), 0.3);
    R_clean[f] = mmmsim::composeEuler(mmmsim::kXZY, clean);
    for (int k = 0; k < 3; ++k) in.frames(f, ls + k) = clean[k] + noise(rng);
    in.frames(f, rs) = 0.7, in.frames(f, rs + 1) = M_PI / 2, in.frames(f, rs + 2) = -0.2;  // exactly at lock, still
  }
  FilterReport report;
  const Motion out = filterMmmMotion(in, FilterOptions{}, &report);
  double worst = 0;
  for (int f = 0; f < n; ++f) {
    const Eigen::Vector3d angles(out.frames(f, ls), out.frames(f, ls + 1), out.frames(f, ls + 2));
    ASSERT_TRUE(angles.allFinite()) << f;
    worst = std::max(worst, mmmsim::rotationDistance(R_clean[f], mmmsim::composeEuler(mmmsim::kXZY, angles)));
    for (int k = 0; k < 3; ++k) ASSERT_EQ(out.frames(f, rs + k), in.frames(f, rs + k)) << "RS held at lock, frame " << f;
  }
  EXPECT_LT(worst, 0.01) << "the noise (σ 0.002 rad per angle) filtered, the rotation kept";
}

// Layouts with other Euler sequences take core's per-frame path: a slow Z'X'Y' rotation through ±π.
TEST(AdaptFilter, OtherEulerSequencesGoThroughCore) {
  using mmmsim::JointSpec;
  const auto layout = std::make_shared<const mmmsim::JointLayout>(
      "zxy-test", std::vector<JointSpec>{JointSpec{"J", "j", mmmsim::JointKind::Rotation, mmmsim::kZXY, {true, true, true}, {"Jz", "Jx", "Jy"}}});
  const double rate_hz = 100.0;
  const int n = 1000;
  Motion in(layout, n);
  for (int f = 0; f < n; ++f) {
    in.timestamps_ms[f] = 1000.0 * f / rate_hz;
    const double t = f / rate_hz;
    const Eigen::Vector3d angles(mmmsim::wrapAngle(M_PI + 1.2 * std::sin(2 * M_PI * 0.2 * t)), 0.3 * std::sin(2 * M_PI * 0.1 * t), 0.5);
    for (int k = 0; k < 3; ++k) in.frames(f, k) = angles[k];
  }
  const Motion out = filterMmmMotion(in, FilterOptions{});
  double worst = 0, worst_step = 0;
  for (int f = 0; f < n; ++f) {
    const Eigen::Vector3d a_in(in.frames(f, 0), in.frames(f, 1), in.frames(f, 2)), a_out(out.frames(f, 0), out.frames(f, 1), out.frames(f, 2));
    worst = std::max(worst, mmmsim::rotationDistance(mmmsim::composeEuler(mmmsim::kZXY, a_in), mmmsim::composeEuler(mmmsim::kZXY, a_out)));
    if (f > 0)
      for (int k = 0; k < 3; ++k) worst_step = std::max(worst_step, std::abs(mmmsim::wrapAngle(out.frames(f, k) - out.frames(f - 1, k))));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst_step, 0.1);
}

}  // namespace
