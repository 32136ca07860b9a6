#include "mmmsim/scenarios/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <set>

#include <nlohmann/json.hpp>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/validate/report.hpp"

namespace mmmsim::scenarios {
namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::filesystem::path& source, const std::string& message) {
  throw InputError(source.string() + ": " + message);
}

void onlyKeys(const Json& j, const std::set<std::string>& allowed, const std::filesystem::path& source, const std::string& where) {
  if (!j.is_object()) fail(source, where + " must be an object");
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) fail(source, where + ": unknown key '" + key + "'");
}

double number(const Json& j, const std::filesystem::path& source, const std::string& where) {
  if (!j.is_number()) fail(source, where + " must be a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(source, where + " is not finite");
  return x;
}

std::string text(const Json& j, const std::filesystem::path& source, const std::string& where) {
  if (!j.is_string()) fail(source, where + " must be a string");
  return j.get<std::string>();
}

validate::ReasonCode code(const Json& j, const std::filesystem::path& source, const std::string& where) {
  const std::string name = text(j, source, where);
  const auto c = validate::parseReasonCode(name);
  if (!c) fail(source, where + ": unknown reason code '" + name + "'");
  return *c;
}

std::vector<validate::ReasonCode> codes(const Json& j, const std::filesystem::path& source, const std::string& where) {
  if (!j.is_array()) fail(source, where + " must be an array of reason codes");
  std::vector<validate::ReasonCode> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(code(j[i], source, where + "[" + std::to_string(i) + "]"));
  return out;
}

NamedKeyframe keyframe(const Json& j, const std::filesystem::path& source, const std::string& where, const LayoutPtr& layout, double angle_scale) {
  onlyKeys(j, {"t_ms", "pose", "comment"}, source, where);
  if (!j.contains("t_ms")) fail(source, where + ": missing t_ms");
  NamedKeyframe kf;
  kf.t_ms = number(j["t_ms"], source, where + ".t_ms");
  if (!j.contains("pose")) return kf;
  const Json& pose = j["pose"];
  if (!pose.is_object()) fail(source, where + ".pose must be an object");
  for (const auto& [key, value] : pose.items()) {
    const std::string at = where + ".pose." + key;
    if (layout->componentIndex(key) >= 0) {
      const int c = layout->componentIndex(key);
      const double scale = layout->componentKind(c) == JointKind::Rotation ? angle_scale : 1.0;
      kf.values[key] = number(value, source, at) * scale;
      continue;
    }
    const JointSpec* joint = layout->find(key);
    if (!joint) fail(source, at + ": '" + key + "' is neither a joint nor a joint component of layout " + layout->name());
    if (!value.is_array() || static_cast<int>(value.size()) != joint->dof())
      fail(source, at + ": joint " + key + " needs an array of " + std::to_string(joint->dof()) + " values (" +
                       [&] {
                         std::string names;
                         for (const std::string& c : joint->components) names += (names.empty() ? "" : ", ") + c;
                         return names;
                       }() + ")");
    const double scale = joint->kind == JointKind::Rotation ? angle_scale : 1.0;
    for (int i = 0; i < joint->dof(); ++i) kf.values[joint->components[i]] = number(value[i], source, at + "[" + std::to_string(i) + "]") * scale;
  }
  return kf;
}

bool containsNoCase(const std::string& hay, const std::string& needle) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  return lower(hay).find(lower(needle)) != std::string::npos;
}

}  // namespace

Scenario parseScenario(const std::string& json_text, const std::filesystem::path& source, const LayoutPtr& layout) {
  Json j;
  try {
    j = Json::parse(json_text);
  } catch (const Json::parse_error& e) {
    fail(source, std::string("not valid JSON: ") + e.what());
  }
  onlyKeys(j, {"name", "description", "robot", "subject_height_mm", "layout", "rate_hz", "angle_unit", "keyframes", "motion_file",
               "check", "expect", "comment"},
           source, "scenario");
  Scenario s;
  s.source = source;
  s.name = j.contains("name") ? text(j["name"], source, "name") : source.stem().string();
  if (j.contains("description")) s.description = text(j["description"], source, "description");
  if (j.contains("robot")) s.robot = text(j["robot"], source, "robot");
  if (j.contains("subject_height_mm")) s.subject_height_mm = number(j["subject_height_mm"], source, "subject_height_mm");
  if (!(s.subject_height_mm > 0)) fail(source, "subject_height_mm must be > 0");
  if (j.contains("layout")) s.layout = text(j["layout"], source, "layout");
  if (s.layout != layout->name()) fail(source, "layout '" + s.layout + "' given, but the keyframes are read with layout " + layout->name());
  if (j.contains("rate_hz")) s.rate_hz = number(j["rate_hz"], source, "rate_hz");
  if (!(s.rate_hz > 0)) fail(source, "rate_hz must be > 0");
  double angle_scale = 1.0;
  if (j.contains("angle_unit")) {
    const std::string unit = text(j["angle_unit"], source, "angle_unit");
    if (unit == "deg") angle_scale = std::numbers::pi / 180;
    else if (unit != "rad") fail(source, "angle_unit must be \"deg\" or \"rad\"");
  }
  if (j.contains("keyframes") == j.contains("motion_file")) fail(source, "give either keyframes or motion_file");
  if (j.contains("keyframes")) {
    if (!j["keyframes"].is_array() || j["keyframes"].empty()) fail(source, "keyframes must be a non-empty array");
    for (size_t i = 0; i < j["keyframes"].size(); ++i)
      s.keyframes.push_back(keyframe(j["keyframes"][i], source, "keyframes[" + std::to_string(i) + "]", layout, angle_scale));
    for (size_t i = 1; i < s.keyframes.size(); ++i)
      if (!(s.keyframes[i].t_ms > s.keyframes[i - 1].t_ms)) fail(source, "keyframes[" + std::to_string(i) + "]: t_ms must increase");
  } else {
    s.motion_file = source.parent_path() / text(j["motion_file"], source, "motion_file");
  }
  if (j.contains("check")) {
    const Json& c = j["check"];
    onlyKeys(c, {"limit_margin_rad", "limit_margin_m", "jump_rad", "jump_m", "clearance_mm", "collision_step_rad", "start_tolerance_rad", "timestamp_tolerance"}, source, "check");
    auto opt = [&](const char* key, double& out) {
      if (c.contains(key)) out = number(c[key], source, std::string("check.") + key);
    };
    opt("limit_margin_rad", s.options.limit_margin_rad);
    opt("jump_rad", s.options.jump_rad);
    opt("limit_margin_m", s.options.limit_margin_m);
    opt("jump_m", s.options.jump_m);
    opt("clearance_mm", s.options.clearance_mm);
    opt("collision_step_rad", s.options.collision_step_rad);
    opt("start_tolerance_rad", s.options.start_tolerance_rad);
    opt("timestamp_tolerance", s.options.timestamp_tolerance);
  }
  if (!j.contains("expect")) fail(source, "missing expect");
  const Json& e = j["expect"];
  onlyKeys(e, {"verdict", "codes", "also_allowed", "collision_between", "joints"}, source, "expect");
  const std::string verdict = e.contains("verdict") ? text(e["verdict"], source, "expect.verdict") : "";
  if (verdict != "pass" && verdict != "fail") fail(source, "expect.verdict must be \"pass\" or \"fail\"");
  s.expect.pass = verdict == "pass";
  if (e.contains("codes")) s.expect.codes = codes(e["codes"], source, "expect.codes");
  if (e.contains("also_allowed")) s.expect.also_allowed = codes(e["also_allowed"], source, "expect.also_allowed");
  if (s.expect.pass && !s.expect.codes.empty()) fail(source, "expect: a pass cannot list reason codes");
  if (!s.expect.pass && s.expect.codes.empty()) fail(source, "expect: a fail must list its reason codes");
  if (e.contains("collision_between")) {
    const Json& pairs = e["collision_between"];
    if (!pairs.is_array()) fail(source, "expect.collision_between must be an array of [a, b] pairs");
    for (const Json& p : pairs) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
        fail(source, "expect.collision_between entries must be [\"a\", \"b\"]");
      s.expect.collision_between.emplace_back(p[0].get<std::string>(), p[1].get<std::string>());
    }
  }
  if (e.contains("joints")) {
    if (!e["joints"].is_array()) fail(source, "expect.joints must be an array of strings");
    for (size_t i = 0; i < e["joints"].size(); ++i) s.expect.joints.push_back(text(e["joints"][i], source, "expect.joints[" + std::to_string(i) + "]"));
  }
  return s;
}

Scenario loadScenario(const std::filesystem::path& path, const LayoutPtr& layout) {
  return parseScenario(readWholeFile(path), path, layout);
}

Motion scenarioMotion(const Scenario& s, const LayoutPtr& layout) {
  if (!s.motion_file.empty()) return readMotionText(s.motion_file, layout);
  return synthesizeKeyframes(layout, s.keyframes, s.rate_hz, s.source.string());
}

std::vector<std::string> compareWithExpectation(const Expectation& expect, const validate::CheckResult& result,
                                                const validate::CheckInput& input) {
  using validate::ReasonCode;
  std::vector<std::string> out;
  if (expect.pass != result.pass) out.push_back(std::string("expected ") + (expect.pass ? "pass" : "fail") + ", got " + (result.pass ? "pass" : "fail"));
  for (ReasonCode c : expect.codes)
    if (result.count(c) == 0) out.push_back("missing " + std::string(validate::codeName(c)));
  for (ReasonCode c : validate::kAllReasonCodes) {
    if (result.count(c) == 0) continue;
    const bool listed = std::find(expect.codes.begin(), expect.codes.end(), c) != expect.codes.end() ||
                        std::find(expect.also_allowed.begin(), expect.also_allowed.end(), c) != expect.also_allowed.end();
    if (!listed) out.push_back("unexpected " + std::string(validate::codeName(c)) + " (" + std::to_string(result.count(c)) + ")");
  }
  for (const auto& [a, b] : expect.collision_between) {
    bool found = false;
    for (const validate::Violation& v : result.violations) {
      if (v.code != ReasonCode::SelfCollision || !input.model) continue;
      const mjModel& m = *input.model;
      auto names = [&](int g) {
        const char* body = mj_id2name(&m, mjOBJ_BODY, m.geom_bodyid[g]);
        return validate::geomName(m, g) + " " + (body ? body : "");
      };
      const std::string na = names(v.geom_a), nb = names(v.geom_b);
      found |= (containsNoCase(na, a) && containsNoCase(nb, b)) || (containsNoCase(na, b) && containsNoCase(nb, a));
    }
    if (!found) out.push_back("no SELF_COLLISION between '" + a + "' and '" + b + "'");
  }
  for (const std::string& joint : expect.joints) {
    bool found = false;
    for (const validate::Violation& v : result.violations)
      if (input.trajectory && v.joint >= 0 && containsNoCase(validate::jointNameOf(v, *input.trajectory), joint)) found = true;
    if (!found) out.push_back("no violation on a joint matching '" + joint + "'");
  }
  return out;
}

}  // namespace mmmsim::scenarios
