#include "mmmsim/models/robot_profile.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::models {

namespace detail {
const char* armar3ProfileText();
}

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& message) { throw InputError(source + ": " + message); }

std::optional<double> number(const json& obj, const char* key, const std::string& where, const std::string& source,
                             bool allow_negative = false) {
  auto it = obj.find(key);
  if (it == obj.end()) return std::nullopt;
  if (!it->is_number()) fail(source, where + "." + key + " must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || (!allow_negative && v < 0)) fail(source, where + "." + key + " must be a finite non-negative number");
  return v;
}

JointLimits parseLimits(const json& obj, const std::string& where, const std::string& source, bool allow_range) {
  if (!obj.is_object()) fail(source, where + " must be an object");
  static const std::set<std::string> known = {"velocity_limit", "acceleration_limit", "torque_limit", "position_margin", "range", "comment"};
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!known.count(it.key()) || (it.key() == "range" && !allow_range))
      fail(source, where + ": unknown key '" + it.key() + "'");
  JointLimits l;
  l.velocity_limit = number(obj, "velocity_limit", where, source);
  l.acceleration_limit = number(obj, "acceleration_limit", where, source);
  l.torque_limit = number(obj, "torque_limit", where, source);
  l.position_margin = number(obj, "position_margin", where, source);
  if (auto r = obj.find("range"); r != obj.end()) {
    if (!r->is_array() || r->size() != 2 || !(*r)[0].is_number() || !(*r)[1].is_number())
      fail(source, where + ".range must be [lo, hi]");
    l.range_lo = (*r)[0].get<double>();
    l.range_hi = (*r)[1].get<double>();
    if (!std::isfinite(*l.range_lo) || !std::isfinite(*l.range_hi) || *l.range_lo > *l.range_hi)
      fail(source, where + ".range must be finite with lo <= hi");
  }
  return l;
}

void merge(JointLimits& into, const JointLimits& from) {
  auto m = [](std::optional<double>& a, const std::optional<double>& b) {
    if (b) a = b;
  };
  m(into.velocity_limit, from.velocity_limit);
  m(into.acceleration_limit, from.acceleration_limit);
  m(into.torque_limit, from.torque_limit);
  m(into.position_margin, from.position_margin);
  m(into.range_lo, from.range_lo);
  m(into.range_hi, from.range_hi);
}

}  // namespace

RobotProfile RobotProfile::parse(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    fail(source, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) fail(source, "the profile must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "robot" && it.key() != "defaults" && it.key() != "joints" && it.key() != "comment")
      fail(source, "unknown key '" + it.key() + "' (known: robot, comment, defaults, joints)");
  RobotProfile p;
  p.source = source;
  if (!j.contains("robot") || !j["robot"].is_string()) fail(source, "\"robot\" (a string) is required");
  p.robot = j["robot"].get<std::string>();
  if (j.contains("defaults")) p.defaults = parseLimits(j["defaults"], "defaults", source, false);
  if (!j.contains("joints") || !j["joints"].is_object()) fail(source, "\"joints\" (an object) is required");
  for (auto it = j["joints"].begin(); it != j["joints"].end(); ++it)
    p.joints[it.key()] = parseLimits(it.value(), "joints.\"" + it.key() + "\"", source, true);
  return p;
}

RobotProfile RobotProfile::load(const std::filesystem::path& path) { return parse(readWholeFile(path), path.string()); }

JointLimits RobotProfile::limitsFor(const std::string& mjcf_name, const std::string& other_name) const {
  JointLimits l = defaults;
  if (auto it = joints.find(mjcf_name); it != joints.end()) merge(l, it->second);
  if (!other_name.empty())
    if (auto it = joints.find(other_name); it != joints.end()) merge(l, it->second);
  return l;
}

ModelDescription RobotProfile::apply(const ModelDescription& d, const std::map<std::string, std::string>& alias) const {
  std::map<std::string, std::string> reverse;  // MJCF name → alternative name
  for (const auto& [other, mjcf] : alias) reverse[mjcf] = other;
  std::string unknown;
  for (const auto& [name, limits] : joints) {
    std::string mjcf = name;
    if (auto a = alias.find(name); a != alias.end()) mjcf = a->second;
    if (d.jointIndex(mjcf) < 0) unknown += (unknown.empty() ? "'" : ", '") + name + "'";
  }
  if (!unknown.empty()) fail(source, "model '" + d.name() + "' has no joint " + unknown);
  std::vector<JointDesc> js;
  for (int i = 0; i < d.dof(); ++i) {
    JointDesc j = d.joint(i);
    auto r = reverse.find(j.name);
    const JointLimits l = limitsFor(j.name, r == reverse.end() ? std::string() : r->second);
    if (l.velocity_limit) j.velocity_limit = *l.velocity_limit;
    if (l.acceleration_limit) j.acceleration_limit = *l.acceleration_limit;
    if (l.torque_limit) j.torque_limit = *l.torque_limit;
    if (l.range_lo && l.range_hi) {
      j.limited = true;
      j.range_lo = *l.range_lo;
      j.range_hi = *l.range_hi;
    }
    js.push_back(j);
  }
  return d.withJoints(js);
}

const std::string& armar3ProfileJson() {
  static const std::string text = detail::armar3ProfileText();
  return text;
}

const RobotProfile& armar3DefaultProfile() {
  static const RobotProfile p = RobotProfile::parse(armar3ProfileJson(), "models/profiles/armar3.json");
  return p;
}

std::optional<RobotProfile> builtinRobotProfile(const std::string& name) {
  if (name == "armar3") return armar3DefaultProfile();
  return std::nullopt;
}

}  // namespace mmmsim::models
