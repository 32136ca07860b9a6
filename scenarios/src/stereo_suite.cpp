// Drawing the tracker's evaluation suite (see stereo_suite.hpp).
#include "mmmsim/scenarios/stereo_suite.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <regex>
#include <stdexcept>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::scenarios {
namespace {

using ordered_json = nlohmann::ordered_json;

/// ARMAR-III's eye height above the floor at zero pose (kinematics_facts §1.6) and how far in
/// front of the platform origin the eyes sit.
constexpr double kArmarEyeHeight_m = 1.6675;
constexpr double kArmarEyeForward_m = 0.223;

/// Uniform draws defined by the bits of mt19937_64 alone (the standard fixes that engine's
/// sequence, not the distributions'), so a suite seed means the same scenes everywhere.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1p-53; }
  bool chance(double p) { return uniform(0, 1) < p; }
  size_t index(size_t n) { return std::min(n - 1, static_cast<size_t>(uniform(0, static_cast<double>(n)))); }

 private:
  std::mt19937_64 rng_;
};

double round3(double x) { return std::round(x * 1000) / 1000; }
ordered_json rgb(const std::array<double, 3>& c) {
  return ordered_json::array({round3(std::clamp(c[0], 0.0, 1.0)), round3(std::clamp(c[1], 0.0, 1.0)), round3(std::clamp(c[2], 0.0, 1.0))});
}

/// Skin tones from light to dark (linear RGB); a draw interpolates between neighbours.
std::array<double, 3> skinTone(double u) {
  static constexpr std::array<std::array<double, 3>, 5> kTones{{
      {0.95, 0.80, 0.70}, {0.87, 0.67, 0.55}, {0.72, 0.52, 0.38}, {0.50, 0.34, 0.24}, {0.30, 0.20, 0.14}}};
  const double x = u * (kTones.size() - 1);
  const size_t i = std::min(kTones.size() - 2, static_cast<size_t>(x));
  const double w = x - static_cast<double>(i);
  std::array<double, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = (1 - w) * kTones[i][k] + w * kTones[i + 1][k];
  return c;
}

std::array<double, 3> hsv(double h, double s, double v) {
  const double c = v * s, hp = std::fmod(h * 6, 6.0), x = c * (1 - std::fabs(std::fmod(hp, 2.0) - 1)), m = v - c;
  std::array<double, 3> out{};
  const int sector = static_cast<int>(hp);
  const std::array<std::array<double, 3>, 6> table{{{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  for (int k = 0; k < 3; ++k) out[k] = table[static_cast<size_t>(std::clamp(sector, 0, 5))][k] + m;
  return out;
}

/// A garment colour: with probability `skin_like` close to the skin (the hard case for skin
/// blobs), else any hue at moderate saturation and brightness `v_lo`…`v_hi`.
std::array<double, 3> garment(Draw& d, const std::array<double, 3>& skin, double skin_like, double v_lo, double v_hi) {
  if (d.chance(skin_like)) {
    std::array<double, 3> c = skin;
    for (double& x : c) x += d.uniform(-0.05, 0.05);
    return c;
  }
  return hsv(d.uniform(0, 1), d.uniform(0.15, 0.9), d.uniform(v_lo, v_hi));
}

ordered_json drawSubject(Draw& d, const SuiteOptions& o, double extra_distance_m, double& height_m, double& distance_m) {
  height_m = d.uniform(o.height_min_m, o.height_max_m);
  const double bmi = d.uniform(19, 29);
  // A walking clip's centre is placed so that its nearest point stays at distance_min_m or more.
  const double near_m = o.distance_min_m + extra_distance_m;
  distance_m = d.uniform(near_m, std::max(o.distance_max_m, near_m));
  const std::array<double, 3> skin = skinTone(d.uniform(0, 1));
  const double r = d.uniform(0, 1);
  const char* texture = r < 0.5 ? "none" : r < 0.75 ? "checker" : "speckle";
  ordered_json s;
  s["height_m"] = round3(height_m);
  s["mass_kg"] = std::round(bmi * height_m * height_m);
  s["x_m"] = round3(d.uniform(-0.3, 0.3));
  s["y_m"] = round3(distance_m);
  s["yaw_deg"] = std::round(10 * (180 + d.uniform(-o.yaw_max_deg, o.yaw_max_deg))) / 10;
  s["skin_rgb"] = rgb(skin);
  s["shirt_rgb"] = rgb(garment(d, skin, 0.15, 0.2, 0.9));
  s["trousers_rgb"] = rgb(garment(d, skin, 0.10, 0.1, 0.6));
  s["shoes_rgb"] = rgb(hsv(d.uniform(0, 1), d.uniform(0, 0.5), d.uniform(0.05, 0.3)));
  s["sleeves"] = d.chance(0.4) ? "short" : "long";
  s["shirt_texture"] = texture;
  return s;
}

/// ARMAR-III's eyes tilted down to look at 0.6 H on the subject (between hips and chest, so the
/// head and raised hands stay in view), with a little jitter.
ordered_json drawCameras(Draw& d, double height_m, double distance_m) {
  const double tilt_rad = std::atan2(kArmarEyeHeight_m - 0.6 * height_m, distance_m - kArmarEyeForward_m) + d.uniform(-0.03, 0.03);
  ordered_json c;
  c["rig"] = "armar3";
  c["fovy_deg"] = 48.5;
  c["width"] = 640;
  c["height"] = 480;
  c["robot_joints"] = {{"Cameras", round3(tilt_rad)}};
  return c;
}

ordered_json drawScene(Draw& d, const SuiteOptions& o) {
  ordered_json s;
  s["background_rgb"] = rgb(hsv(d.uniform(0, 1), d.uniform(0, 0.3), d.uniform(0.35, 0.8)));
  s["ambient"] = round3(d.uniform(0.15, 0.4));
  s["diffuse"] = round3(d.uniform(0.4, 0.8));
  s["light_direction"] = ordered_json::array({round3(d.uniform(-0.6, 0.6)), round3(d.uniform(-0.2, 0.8)), -1.0});
  s["noise_sigma"] = std::round(10 * d.uniform(0, o.noise_max)) / 10;
  return s;
}

}  // namespace

std::vector<SuiteScene> drawStereoSuite(const SuiteOptions& o) {
  if (o.captures.empty() && o.keyframe_scenes.empty()) throw std::invalid_argument("no captures and no keyframe scenes to draw motion from");
  if (o.count < 0 || !(o.clip_min_s > 0 && o.clip_min_s <= o.clip_max_s) || !(o.height_min_m <= o.height_max_m) ||
      !(o.distance_min_m <= o.distance_max_m) || !(o.real_share >= 0 && o.real_share <= 1))
    throw std::invalid_argument("empty range in the suite options");
  Draw d(o.seed);
  // Which scenes use captured motion: exactly round(share · count) of them, spread by a shuffle.
  int real = o.captures.empty() ? 0 : o.keyframe_scenes.empty() ? o.count : static_cast<int>(std::lround(o.real_share * o.count));
  std::vector<bool> is_real(static_cast<size_t>(o.count), false);
  for (int i = 0; i < real; ++i) is_real[static_cast<size_t>(i)] = true;
  for (size_t i = is_real.size(); i > 1; --i) {
    const size_t j = d.index(i);
    const bool t = is_real[i - 1];
    is_real[i - 1] = is_real[j];
    is_real[j] = t;
  }

  std::vector<SuiteScene> scenes;
  for (int i = 0; i < o.count; ++i) {
    SuiteScene scene;
    ordered_json motion;
    double extra_distance_m = 0;
    if (is_real[static_cast<size_t>(i)]) {
      const SuiteCapture& c = o.captures[d.index(o.captures.size())];
      const double length_s = std::min(c.duration_s, d.uniform(o.clip_min_s, o.clip_max_s));
      const double start_s = d.uniform(0, std::max(0.0, c.duration_s - length_s));
      motion["file"] = c.file.string();
      motion["start_s"] = std::floor(start_s * 100) / 100;
      motion["end_s"] = std::floor((start_s + length_s) * 100) / 100;
      motion["speed"] = round3(d.uniform(0.8, 1.25));
      motion["placement"] = "recentre";
      extra_distance_m = c.path_extent_m;
      scene.motion_source = "capture:" + c.name;
    } else {
      const SuiteKeyframeScene& k = o.keyframe_scenes[d.index(o.keyframe_scenes.size())];
      motion = k.motion;
      scene.motion_source = "keyframes:" + k.name;
    }
    double height_m = 0, distance_m = 0;
    ordered_json subject = drawSubject(d, o, extra_distance_m, height_m, distance_m);
    // Hand-made scenes are named "<motion>_<height>m": the suite's own height replaces it.
    const std::string source = std::regex_replace(scene.motion_source.substr(scene.motion_source.find(':') + 1), std::regex("_[0-9]+p[0-9]+m$"), "");
    const long height_cm = std::lround(100 * height_m);
    scene.name = fmt::format("suite{}_{:03d}_{}_{}p{:02d}m", o.seed, i, source, height_cm / 100, height_cm % 100);
    ordered_json& s = scene.scenario;
    s["name"] = scene.name;
    s["description"] = fmt::format("Generated tracker evaluation scene {} of suite seed {}: a {:.2f} m subject {:.1f} m from ARMAR-III, "
                                   "motion from {}.", i, o.seed, height_m, distance_m, scene.motion_source);
    s["rate_hz"] = 30;
    s["subject"] = std::move(subject);
    s["cameras"] = drawCameras(d, height_m, distance_m);
    s["scene"] = drawScene(d, o);
    s["motion"] = std::move(motion);
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

std::vector<SuiteKeyframeScene> keyframeScenesIn(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());  // directory order is not stable
  std::vector<SuiteKeyframeScene> scenes;
  for (const auto& f : files) {
    ordered_json j;
    try {
      j = ordered_json::parse(readWholeFile(f));
    } catch (const ordered_json::parse_error& e) {
      throw InputError(f.string() + ": " + e.what());
    }
    if (!j.contains("motion") || !j["motion"].contains("keyframes")) continue;
    scenes.push_back({f.stem().string(), j["motion"]});
  }
  return scenes;
}

}  // namespace mmmsim::scenarios
