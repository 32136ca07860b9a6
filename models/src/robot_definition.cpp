#include "mmmsim/models/robot_definition.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "mmmsim/core/error.hpp"

namespace mmmsim::models {

namespace detail {
const std::vector<std::pair<std::string, const char*>>& robotDefinitionTexts();
}

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& message) { throw InputError(source + ": " + message); }

void onlyKeys(const json& obj, const std::set<std::string>& known, const std::string& where, const std::string& source) {
  if (!obj.is_object()) fail(source, where + " must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (!known.count(it.key())) fail(source, where + ": unknown key '" + it.key() + "'");
}

std::string text(const json& obj, const char* key, const std::string& where, const std::string& source, bool required) {
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) fail(source, where + ": missing key '" + key + "'");
    return {};
  }
  if (!it->is_string() || it->get<std::string>().empty()) fail(source, where + "." + key + " must be a non-empty string");
  return it->get<std::string>();
}

/// "+x" → (0, +1): axis index and sign.
std::pair<int, double> axisOf(const std::string& a, const std::string& where, const std::string& source) {
  if (a.size() == 2 && (a[0] == '+' || a[0] == '-') && a[1] >= 'x' && a[1] <= 'z') return {a[1] - 'x', a[0] == '+' ? 1.0 : -1.0};
  fail(source, where + " must be one of +x, -x, +y, -y, +z, -z (got '" + a + "')");
}

void parseWorldFrame(const json& obj, RobotDefinition& d) {
  onlyKeys(obj, {"forward", "left", "up", "comment"}, "world_frame", d.source);
  const char* keys[3] = {"forward", "left", "up"};
  for (int i = 0; i < 3; ++i) d.world_forward_left_up[i] = text(obj, keys[i], "world_frame", d.source, true);
  const double det = d.R_mmm_robot().determinant();  // R_mmm_robot() validates the axes
  if (std::abs(det - 1.0) > 1e-9) fail(d.source, "world_frame: forward, left, up must be three different axes of a right-handed frame");
}

void parseFeet(const json& arr, RobotDefinition& d) {
  if (!arr.is_array() || arr.empty()) fail(d.source, "feet must be a non-empty array");
  std::set<std::string> names;
  for (size_t i = 0; i < arr.size(); ++i) {
    const std::string where = "feet[" + std::to_string(i) + "]";
    onlyKeys(arr[i], {"name", "body", "site", "geoms", "comment"}, where, d.source);
    FootDefinition f{text(arr[i], "name", where, d.source, true), text(arr[i], "body", where, d.source, true),
                     text(arr[i], "site", where, d.source, true), {}};
    if (!names.insert(f.name).second) fail(d.source, where + ": foot '" + f.name + "' given twice");
    const json& g = arr[i].contains("geoms") ? arr[i]["geoms"] : json();
    if (!g.is_array() || g.empty()) fail(d.source, where + ".geoms must be a non-empty array of geom names");
    for (const json& name : g) {
      if (!name.is_string() || name.get<std::string>().empty()) fail(d.source, where + ".geoms: every entry must be a geom name");
      f.geoms.push_back(name.get<std::string>());
    }
    d.feet.push_back(std::move(f));
  }
}

void parseGround(const json& obj, RobotDefinition& d) {
  GroundThresholds& g = d.ground;
  const std::map<std::string, double*> fields = {
      {"penetration_mm", &g.penetration_mm},         {"floating_height_mm", &g.floating_height_mm},
      {"floating_duration_ms", &g.floating_duration_ms}, {"stance_height_mm", &g.stance_height_mm},
      {"stance_vertical_speed_mm_s", &g.stance_vertical_speed_mm_s}, {"slip_speed_mm_s", &g.slip_speed_mm_s},
      {"slip_mm", &g.slip_mm}};
  if (!obj.is_object()) fail(d.source, "ground_checks must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (it.key() == "comment") continue;
    const auto f = fields.find(it.key());
    if (f == fields.end()) fail(d.source, "ground_checks: unknown key '" + it.key() + "'");
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0)
      fail(d.source, "ground_checks." + it.key() + " must be a finite non-negative number");
    *f->second = it->get<double>();
  }
}

void parseDynamics(const json& obj, RobotDefinition& d) {
  DynamicsThresholds& t = d.dynamics;
  const std::map<std::string, double*> fields = {{"cop_margin_mm", &t.cop_margin_mm}, {"flight_force_fraction", &t.flight_force_fraction}};
  if (!obj.is_object()) fail(d.source, "dynamics must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (it.key() == "comment") continue;
    const auto f = fields.find(it.key());
    if (f == fields.end()) fail(d.source, "dynamics: unknown key '" + it.key() + "'");
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0)
      fail(d.source, "dynamics." + it.key() + " must be a finite non-negative number");
    *f->second = it->get<double>();
  }
}

void parseSegments(const json& obj, RobotDefinition& d) {
  if (!obj.is_object()) fail(d.source, "segments must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string where = "segments." + it.key();
    onlyKeys(*it, {"mmm", "robot", "site", "weight", "comment"}, where, d.source);
    SegmentCorrespondence c{text(*it, "mmm", where, d.source, true), text(*it, "robot", where, d.source, true),
                            text(*it, "site", where, d.source, false)};
    if (it->contains("weight")) {
      const json& w = (*it)["weight"];
      if (!w.is_number() || !std::isfinite(w.get<double>()) || w.get<double>() < 0)
        fail(d.source, where + ".weight must be a finite non-negative number");
      c.weight = w.get<double>();
    }
    d.segments[it.key()] = c;
  }
}

void parseReference(const json& obj, RobotDefinition& d) {
  if (!obj.is_object()) fail(d.source, "retarget_reference must be an object");
  onlyKeys(obj, {"joints", "comment"}, "retarget_reference", d.source);
  if (!obj.contains("joints") || !obj["joints"].is_object()) fail(d.source, "retarget_reference.joints must be an object (joint → rad)");
  for (auto it = obj["joints"].begin(); it != obj["joints"].end(); ++it) {
    if (!it->is_number() || !std::isfinite(it->get<double>()))
      fail(d.source, "retarget_reference.joints." + it.key() + " must be a finite number (rad or mm)");
    d.retarget_reference[it.key()] = it->get<double>();
  }
}

void parseRetargetOptions(const json& obj, RobotDefinition& d) {
  if (!obj.is_object()) fail(d.source, "retarget_options must be an object");
  const std::vector<std::string>& keys = retargetOptionKeys();
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (it.key() == "comment") continue;
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) fail(d.source, "retarget_options: unknown key '" + it.key() + "'");
    if (it.key() == "self_collision") {  // the one switch among the numbers, kept as 0 / 1
      if (!it->is_boolean()) fail(d.source, "retarget_options.self_collision must be true or false");
      d.retarget_options[it.key()] = it->get<bool>() ? 1.0 : 0.0;
      continue;
    }
    if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0)
      fail(d.source, "retarget_options." + it.key() + " must be a finite non-negative number");
    if (it.key() == "max_iterations" && (!it->is_number_integer() || it->get<long long>() < 1))
      fail(d.source, "retarget_options.max_iterations must be a positive integer");
    d.retarget_options[it.key()] = it->get<double>();
  }
}

void parseMjcf(const json& obj, RobotDefinition& d) {
  onlyKeys(obj, {"source", "hint", "model", "comment"}, "mjcf", d.source);
  d.mjcf_source = text(obj, "source", "mjcf", d.source, true);
  if (d.mjcf_source != "user" && d.mjcf_source != "generated")
    fail(d.source, "mjcf.source must be \"user\" (the MJCF given with --robot-mjcf) or \"generated\" (mmmsim builds it: mjcf.model)");
  d.mjcf_hint = text(obj, "hint", "mjcf", d.source, false);
  d.mjcf_model = text(obj, "model", "mjcf", d.source, d.generated());
  if (!d.generated() && !d.mjcf_model.empty()) fail(d.source, "mjcf.model applies to \"source\": \"generated\" only");
}

}  // namespace

const std::vector<std::string>& retargetOptionKeys() {
  static const std::vector<std::string> keys{"self_collision", "orientation_weight", "landmark_weight", "pelvis_weight", "contact_weight",
                                             "floor_weight",       "previous_weight", "limit_margin",  "max_iterations"};
  return keys;
}

Eigen::Matrix3d RobotDefinition::R_mmm_robot() const {
  // Column j of R_mmm_robot is the robot's world axis j in MMM coordinates. MMM: forward = +y,
  // left = −x, up = +z. The robot's axis a (e.g. "+x" = forward) is the MMM direction of the
  // semantic axis it names.
  const std::array<std::array<double, 3>, 3> mmm_of_semantic{{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}};  // forward, left, up
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  std::array<bool, 3> seen{};
  for (int s = 0; s < 3; ++s) {
    const auto [axis, sign] = axisOf(world_forward_left_up[s], "world_frame axis", source);
    if (seen[axis]) fail(source, "world_frame: forward, left, up must be three different axes of a right-handed frame");
    seen[axis] = true;
    for (int r = 0; r < 3; ++r) R(r, axis) = sign * mmm_of_semantic[s][r];
  }
  return R;
}

RobotDefinition RobotDefinition::parse(const std::string& json_text, const std::string& source_name) {
  RobotDefinition d;
  d.source = source_name;
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::parse_error& e) {
    fail(source_name, std::string("not valid JSON: ") + e.what());
  }
  onlyKeys(j, {"robot", "comment", "mjcf", "world_frame", "floating_base", "collision_pairs", "floor", "feet", "ground_checks", "dynamics",
                "segments", "retarget_reference", "retarget_options", "profile"},
           "the definition", source_name);
  d.robot = text(j, "robot", "the definition", source_name, true);
  if (!j.contains("mjcf")) fail(source_name, "missing key 'mjcf'");
  parseMjcf(j["mjcf"], d);
  d.profile = text(j, "profile", "the definition", source_name, false);
  if (!j.contains("world_frame")) fail(source_name, "missing key 'world_frame' (the robot's forward, left and up axes)");
  parseWorldFrame(j["world_frame"], d);
  if (j.contains("floating_base")) {
    onlyKeys(j["floating_base"], {"joint", "comment"}, "floating_base", source_name);
    d.floating_base_joint = text(j["floating_base"], "joint", "floating_base", source_name, true);
  }
  if (j.contains("collision_pairs")) {
    const std::string rule = j["collision_pairs"].is_string() ? j["collision_pairs"].get<std::string>() : std::string();
    if (rule != "model" && !(rule == "generated" && d.generated()))
      fail(source_name, std::string("collision_pairs must be \"model\" (the MJCF's own pairs and contype/conaffinity)") +
                            (d.generated() ? " or \"generated\" (the generated allowed-collision list)" : ""));
    d.collision_pairs = rule;
  }
  if (j.contains("floor")) {
    onlyKeys(j["floor"], {"geom", "comment"}, "floor", source_name);
    d.floor_geom = text(j["floor"], "geom", "floor", source_name, true);
  }
  if (j.contains("feet")) parseFeet(j["feet"], d);
  if (d.feet.empty() != d.floor_geom.empty()) fail(source_name, "feet and floor go together (the ground checks need both)");
  if (j.contains("ground_checks")) parseGround(j["ground_checks"], d);
  if (j.contains("dynamics")) parseDynamics(j["dynamics"], d);
  if (j.contains("segments")) parseSegments(j["segments"], d);
  if (j.contains("retarget_reference")) parseReference(j["retarget_reference"], d);
  if (j.contains("retarget_options")) parseRetargetOptions(j["retarget_options"], d);
  return d;
}

RobotDefinition RobotDefinition::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the robot definition");
  std::stringstream s;
  s << in.rdbuf();
  return parse(s.str(), path.string());
}

const std::array<std::string, 6>& floatingBaseColumns() {
  static const std::array<std::string, 6> names{"base_x", "base_y", "base_z", "base_yaw", "base_pitch", "base_roll"};
  return names;
}

std::vector<std::string> builtinRobotDefinitionNames() {
  std::vector<std::string> names;
  for (const auto& [name, text] : detail::robotDefinitionTexts()) names.push_back(name);
  return names;
}

std::optional<RobotDefinition> builtinRobotDefinition(const std::string& name) {
  for (const auto& [file_name, text] : detail::robotDefinitionTexts())
    if (file_name == name) return RobotDefinition::parse(text, "models/robots/" + name + ".json");
  return std::nullopt;
}

bool namesRobotDefinition(const std::string& robot) {
  for (const auto& [file_name, text] : detail::robotDefinitionTexts())
    if (file_name == robot) return true;
  return std::filesystem::path(robot).extension() == ".json";
}

}  // namespace mmmsim::models
