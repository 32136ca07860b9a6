// Stereo scenario files (JSON; format in scenarios/stereo/README.md).
#include "mmmsim/render/stereo_scenario.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/min_jerk.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/render/keyframe_motion.hpp"
#include "mmmsim/render/motion_clip.hpp"

namespace mmmsim::render {
namespace {

using nlohmann::json;

/// Reads typed values out of one JSON object and reports errors as "file: path: message".
class Reader {
 public:
  Reader(const json& object, std::string file, std::string where) : j_(object), file_(std::move(file)), where_(std::move(where)) {
    if (!j_.is_object()) fail("expected an object");
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(file_ + ": " + (where_.empty() ? std::string("top level") : where_) + ": " + message);
  }
  std::string path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  bool has(const std::string& key) { seen_.insert(key); return j_.contains(key); }
  const json& raw(const std::string& key) { seen_.insert(key); return j_.at(key); }
  Reader object(const std::string& key) {
    seen_.insert(key);
    if (!j_.contains(key)) return Reader(json::object(), file_, path(key));
    return Reader(j_.at(key), file_, path(key));
  }
  double number(const std::string& key, double fallback, double lo = -1e300, double hi = 1e300) {
    if (!has(key)) return fallback;
    const json& v = j_.at(key);
    if (!v.is_number()) Reader(json::object(), file_, path(key)).fail("expected a number");
    const double x = v.get<double>();
    if (!(x >= lo && x <= hi))
      Reader(json::object(), file_, path(key)).fail("value " + v.dump() + " outside [" + json(lo).dump() + ", " + json(hi).dump() + "]");
    return x;
  }
  int integer(const std::string& key, int fallback, int lo, int hi) {
    if (!has(key)) return fallback;
    const json& v = j_.at(key);
    if (!v.is_number_integer()) Reader(json::object(), file_, path(key)).fail("expected an integer");
    const long long x = v.get<long long>();
    if (x < lo || x > hi) Reader(json::object(), file_, path(key)).fail("value outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(x);
  }
  bool boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    if (!j_.at(key).is_boolean()) Reader(json::object(), file_, path(key)).fail("expected true or false");
    return j_.at(key).get<bool>();
  }
  std::string text(const std::string& key, const std::string& fallback, const std::set<std::string>& allowed = {}) {
    if (!has(key)) return fallback;
    if (!j_.at(key).is_string()) Reader(json::object(), file_, path(key)).fail("expected a string");
    std::string s = j_.at(key).get<std::string>();
    if (!allowed.empty() && !allowed.count(s)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Reader(json::object(), file_, path(key)).fail("'" + s + "' is not one of " + list);
    }
    return s;
  }
  Eigen::VectorXd vector(const json& v, const std::string& key, int size) const {
    if (!v.is_array() || (size >= 0 && static_cast<int>(v.size()) != size))
      Reader(json::object(), file_, path(key)).fail(size >= 0 ? "expected an array of " + std::to_string(size) + " numbers" : "expected an array of numbers");
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number()) Reader(json::object(), file_, path(key) + "[" + std::to_string(i) + "]").fail("expected a number");
      out[static_cast<Eigen::Index>(i)] = v[i].get<double>();
    }
    return out;
  }
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) {
    if (!has(key)) return fallback;
    return vector(j_.at(key), key, 3);
  }
  Eigen::Vector3d rgb(const std::string& key, const Eigen::Vector3d& fallback) {
    Eigen::Vector3d c = vec3(key, fallback);
    if ((c.array() < 0).any() || (c.array() > 1).any()) Reader(json::object(), file_, path(key)).fail("colour components must be in [0, 1]");
    return c;
  }
  /// Every key of the object must have been asked for.
  void done() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) Reader(json::object(), file_, path(it.key())).fail("unknown key");
  }
  const json& json_value() const { return j_; }
  const std::string& file() const { return file_; }

 private:
  json j_;
  std::string file_, where_;
  std::set<std::string> seen_;
};

// Keeps temporaries alive for Readers created from json::object().
Subject readSubject(Reader r) {
  Subject s;
  s.height_m = r.number("height_m", s.height_m, 1.2, 2.2);
  s.mass_kg = r.number("mass_kg", s.mass_kg, 20, 200);
  s.x_m = r.number("x_m", s.x_m, -20, 20);
  s.y_m = r.number("y_m", s.y_m, -20, 20);
  s.yaw_deg = r.number("yaw_deg", s.yaw_deg, -360, 360);
  Appearance& a = s.appearance;
  a.skin_rgb = r.rgb("skin_rgb", a.skin_rgb);
  a.shirt_rgb = r.rgb("shirt_rgb", a.shirt_rgb);
  a.trousers_rgb = r.rgb("trousers_rgb", a.trousers_rgb);
  a.shoes_rgb = r.rgb("shoes_rgb", a.shoes_rgb);
  a.short_sleeves = r.text("sleeves", "long", {"long", "short"}) == "short";
  a.shirt_texture = r.text("shirt_texture", a.shirt_texture, {"none", "checker", "speckle"});
  r.done();
  return s;
}

CameraSetup readCameras(Reader r) {
  CameraSetup c;
  c.rig = r.text("rig", "armar3", {"armar3", "free"}) == "free" ? CameraSetup::Rig::Free : CameraSetup::Rig::Armar3;
  c.fovy_deg = r.number("fovy_deg", c.fovy_deg, 5, 150);
  c.width = r.integer("width", c.width, 16, 4096);
  c.height = r.integer("height", c.height, 16, 4096);
  if (c.rig == CameraSetup::Rig::Armar3) {
    c.robot_x_m = r.number("robot_x_m", 0, -20, 20);
    c.robot_y_m = r.number("robot_y_m", 0, -20, 20);
    c.robot_yaw_deg = r.number("robot_yaw_deg", 0, -360, 360);
    if (r.has("robot_joints")) {
      const json& joints = r.raw("robot_joints");
      if (!joints.is_object()) r.fail("robot_joints: expected an object of joint name → value");
      for (auto it = joints.begin(); it != joints.end(); ++it) {
        if (!it->is_number()) r.fail("robot_joints." + it.key() + ": expected a number");
        c.robot_joints[it.key()] = it->get<double>();
      }
    }
  } else {
    c.position_m = r.vec3("position_m", c.position_m);
    c.look_at_m = r.vec3("look_at_m", c.look_at_m);
    c.baseline_m = r.number("baseline_mm", 1000 * c.baseline_m, 1, 2000) / 1000.0;
    if ((c.look_at_m - c.position_m).norm() < 1e-3) r.fail("look_at_m must differ from position_m");
  }
  r.done();
  return c;
}

SceneLook readScene(Reader r) {
  SceneLook s;
  s.background_rgb = r.rgb("background_rgb", s.background_rgb);
  s.backdrop_distance_m = r.number("backdrop_distance_m", s.backdrop_distance_m, 0, 20);
  s.floor_rgb1 = r.rgb("floor_rgb1", s.floor_rgb1);
  s.floor_rgb2 = r.rgb("floor_rgb2", s.floor_rgb2);
  s.ambient = r.number("ambient", s.ambient, 0, 1);
  s.diffuse = r.number("diffuse", s.diffuse, 0, 1);
  s.light_direction = r.vec3("light_direction", s.light_direction);
  if (s.light_direction.norm() < 1e-9) r.fail("light_direction must not be zero");
  s.headlight = r.number("headlight", s.headlight, 0, 1);
  s.shadows = r.boolean("shadows", s.shadows);
  s.noise_sigma = r.number("noise_sigma", s.noise_sigma, 0, 100);
  r.done();
  return s;
}

/// One keyframe: "t_ms", joint values by layout joint name ("RS": [x, z, y]) or MJCF component
/// name ("RSx_joint": x); "root_offset_mm" moves the root from its standing position.
Keyframe readKeyframe(Reader r, const LayoutPtr& layout, double height_m) {
  Keyframe k;
  k.t_ms = r.number("t_ms", -1);
  if (!r.has("t_ms")) r.fail("missing t_ms");
  k.q = Eigen::VectorXd::Zero(layout->dof());
  const JointSpec& tRT = layout->at("tRT");
  k.q[tRT.offset + 2] = 1000.0 * models::MmmSegmentFractions::kRootHeight * height_m;
  if (r.has("joints")) {
    Reader joints = r.object("joints");
    for (auto it = joints.json_value().begin(); it != joints.json_value().end(); ++it) {
      const std::string& name = it.key();
      joints.has(name);
      if (const JointSpec* j = layout->find(name)) {
        const Eigen::VectorXd v = joints.vector(*it, name, j->dof());
        k.q.segment(j->offset, j->dof()) = v;
      } else if (const int c = layout->componentIndex(name); c >= 0) {
        if (!it->is_number()) joints.fail(name + ": expected a number");
        k.q[c] = it->get<double>();
      } else {
        joints.fail("unknown MMM joint '" + name + "' (use names like RS or RSx_joint)");
      }
    }
  }
  if (r.has("root_offset_mm")) {
    const Eigen::Vector3d offset = r.vec3("root_offset_mm", Eigen::Vector3d::Zero());
    k.q.segment<3>(tRT.offset) += offset;
  }
  for (Eigen::Index i = 0; i < k.q.size(); ++i)
    if (!std::isfinite(k.q[i])) r.fail("non-finite joint value");
  r.done();
  return k;
}

/// `motion.file`: a captured motion, cut to [start_s, end_s], played at `speed` and (placement
/// "recentre", the default) moved to the subject frame's origin facing +y, its root path scaled from
/// the captured person's height to the subject's; "as_is" keeps the file's root path unchanged.
Motion readMotionFileSection(Reader& m, const std::filesystem::path& base_dir, const MotionFileReader& read_motion,
                             double subject_height_m) {
  std::filesystem::path file = m.text("file", "");
  if (file.is_relative()) file = base_dir / file;
  const double start_s = m.number("start_s", 0, 0, 1e6);
  const double end_s = m.number("end_s", -1, -1, 1e6);
  const double speed = m.number("speed", 1, 0.05, 20);
  const std::string placement = m.text("placement", "recentre", {"recentre", "as_is"});
  if (end_s >= 0 && end_s <= start_s) m.fail("end_s must be greater than start_s");
  MotionFileContent content = read_motion(file);
  if (content.mmm.layout->name() != mmmLayout()->name()) m.fail(file.string() + " is not an MMM motion");
  if (content.mmm.frameCount() == 0) m.fail(file.string() + " holds no frames");
  const bool window_has_frames = [&] {
    const double t0_ms = content.mmm.timestamps_ms.front();
    for (double t_ms : content.mmm.timestamps_ms)
      if (t_ms - t0_ms >= 1000 * start_s && (end_s < 0 || t_ms - t0_ms <= 1000 * end_s)) return true;
    return false;
  }();
  if (!window_has_frames)
    m.fail(fmt::format("the window [{}, {}] s holds no frame of {} ({:.2f} s long)", start_s, end_s < 0 ? "end" : fmt::format("{}", end_s),
                       file.string(), content.mmm.durationMs() / 1000));
  const Motion clip = clipMotion(content.mmm, 1000 * start_s, end_s < 0 ? -1 : 1000 * end_s, speed);
  if (placement == "as_is") return clip;
  const double height_scale = content.height_m ? subject_height_m / *content.height_m : 1.0;
  return recentreMmmMotion(clip, height_scale);
}

}  // namespace

MotionFileContent readMmmTextMotion(const std::filesystem::path& path) { return {readMotionText(path, mmmLayout()), std::nullopt}; }

StereoScenario parseStereoScenario(const std::string& json_text, const std::string& source_name,
                                   const std::filesystem::path& base_dir, const MotionFileReader& read_motion) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    // nlohmann's message already says "at line L, column C".
    throw InputError(source_name + ": " + e.what());
  }
  Reader r(root, source_name, "");
  StereoScenario s;
  s.source = source_name;
  s.name = r.text("name", std::filesystem::path(source_name).stem().string());
  s.description = r.text("description", "");
  s.rate_hz = r.number("rate_hz", s.rate_hz, 1, 1000);
  s.frames = r.integer("frames", 0, 0, 1000000);
  s.subject = readSubject(r.object("subject"));
  s.cameras = readCameras(r.object("cameras"));
  s.scene = readScene(r.object("scene"));

  if (!r.has("motion")) r.fail("missing 'motion'");
  Reader m = r.object("motion");
  const LayoutPtr& layout = mmmLayout();
  if (m.has("file")) {
    s.motion = readMotionFileSection(m, base_dir, read_motion, s.subject.height_m);
  } else if (m.has("keyframes")) {
    const json& list = m.raw("keyframes");
    if (!list.is_array() || list.empty()) m.fail("keyframes: expected a non-empty array");
    std::vector<Keyframe> keyframes;
    for (size_t i = 0; i < list.size(); ++i) {
      keyframes.push_back(readKeyframe(Reader(list[i], source_name, m.path("keyframes[" + std::to_string(i) + "]")),
                                       layout, s.subject.height_m));
      if (i && !(keyframes[i].t_ms > keyframes[i - 1].t_ms))
        m.fail("keyframes[" + std::to_string(i) + "].t_ms must be greater than the previous keyframe's");
    }
    s.motion = synthesizeMinJerk(layout, keyframes, s.rate_hz, LastSample::OnGrid);
  } else {
    m.fail("needs 'keyframes' or 'file'");
  }
  m.done();
  r.done();
  if (s.frames == 0) s.frames = static_cast<int>(resampleLinear(s.motion, s.rate_hz, 0).frameCount());
  return s;
}

StereoScenario loadStereoScenario(const std::filesystem::path& path, const MotionFileReader& read_motion) {
  return parseStereoScenario(readWholeFile(path), path.string(), path.parent_path(), read_motion);
}

Motion worldMotion(const StereoScenario& s) {
  const Motion sampled = resampleLinear(s.motion, s.rate_hz, s.frames);
  return placeMmmMotion(sampled, s.subject.x_m, s.subject.y_m, s.subject.yaw_deg * std::numbers::pi / 180.0);
}

}  // namespace mmmsim::render
