#include <cmath>

#include "mmmsim/validate/report.hpp"

namespace mmmsim::validate {
namespace {

using Json = nlohmann::ordered_json;

/// Finite numbers as they are; NaN and ±Inf as null (JSON has no such numbers).
Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

std::string bodyOfGeom(const mjModel& m, int geom) {
  const char* name = mj_id2name(&m, mjOBJ_BODY, m.geom_bodyid[geom]);
  return name ? name : "";
}

Json timeAt(const Trajectory& t, int frame) {
  if (frame < 0 || frame >= static_cast<int>(t.timestamps_ms.size())) return nullptr;
  return number(t.timestamps_ms[frame]);
}

}  // namespace

nlohmann::ordered_json reportJson(const CheckResult& result, const CheckInput& in, const ReportInfo& info) {
  Json j;
  j["schema"] = "mmmsim-check-report/1";
  j["verdict"] = result.pass ? "pass" : "fail";
  j["robot"] = info.robot;
  j["motion"] = info.motion;
  if (!info.converted_from.empty()) j["converted_from"] = info.converted_from;
  if (!info.version.empty()) j["mmmsim_version"] = info.version;
  j["frames"] = result.frames;
  j["checked_states"] = result.checked_states;
  const Trajectory* t = in.trajectory;
  j["duration_ms"] = (t && t->frameCount() > 0) ? number(t->timestamps_ms.back() - t->timestamps_ms.front()) : Json(0.0);
  Json summary = Json::object();
  for (ReasonCode c : kAllReasonCodes) summary[std::string(codeName(c))] = result.count(c);
  j["summary"] = summary;
  if (in.options) {
    const CheckOptions& o = *in.options;
    j["thresholds"] = {{"limit_margin_rad", o.limit_margin_rad},
                       {"limit_margin_mm", o.limit_margin_m * 1000.0},
                       {"jump_rad", o.jump_rad},
                       {"jump_mm", o.jump_m * 1000.0},
                       {"clearance_mm", o.clearance_mm},
                       {"collision_step_rad", o.collision_step_rad},
                       {"start_tolerance_rad", o.start_tolerance_rad},
                       {"timestamp_tolerance", o.timestamp_tolerance},
                       {"between_frames", o.check_between_frames},
                       {"start_state_given", o.start_state.has_value()}};
  }
  if (in.ground) {  // legged robots only: ARMAR-III's reports are unchanged
    const models::GroundThresholds& g = in.ground->thresholds;
    j["ground_thresholds"] = {{"penetration_mm", g.penetration_mm},
                              {"floating_height_mm", g.floating_height_mm},
                              {"floating_duration_ms", g.floating_duration_ms},
                              {"stance_height_mm", g.stance_height_mm},
                              {"stance_vertical_speed_mm_s", g.stance_vertical_speed_mm_s},
                              {"slip_speed_mm_s", g.slip_speed_mm_s},
                              {"slip_mm", g.slip_mm}};
  }
  Json violations = Json::array();
  for (const Violation& v : result.violations) {
    Json e;
    e["code"] = std::string(codeName(v.code));
    e["frame_first"] = v.frame_first;
    e["frame_last"] = v.frame_last;
    if (t) {
      e["time_first_ms"] = timeAt(*t, v.frame_first);
      e["time_last_ms"] = timeAt(*t, v.frame_last);
    }
    if (t && v.joint >= 0) e["joint"] = jointNameOf(v, *t);
    if (v.geom_a >= 0 && in.model) {
      e["geoms"] = {geomName(*in.model, v.geom_a), geomName(*in.model, v.geom_b)};
      e["bodies"] = {bodyOfGeom(*in.model, v.geom_a), bodyOfGeom(*in.model, v.geom_b)};
    }
    if (v.site >= 0 && in.model) e["site"] = siteName(*in.model, v.site);
    e["value"] = number(v.value);
    e["limit"] = number(v.limit);
    e["unit"] = t ? unitOf(v, *t) : "";
    e["frame_worst"] = v.frame_worst;
    if (v.code == ReasonCode::SelfCollision) {
      e["worst_fraction"] = v.worst_fraction;
      e["between_frames"] = v.between_frames;
    }
    if (*v.detail) e["detail"] = v.detail;
    if (!v.message.empty()) e["message"] = v.message;
    violations.push_back(std::move(e));
  }
  j["violations"] = std::move(violations);
  if (t && in.limits) {
    Json joints = Json::array();
    for (int i = 0; i < t->jointCount(); ++i) {
      const JointBinding& b = t->joints[i];
      const JointLimit& l = in.limits->joint[i];
      joints.push_back({{"name", b.name},
                        {"unit", b.translation ? "mm" : "rad"},
                        {"lo", number(b.toFileUnits(l.lo))},
                        {"hi", number(b.toFileUnits(l.hi))},
                        {"velocity_limit", number(b.toFileUnits(l.velocity))},
                        {"acceleration_limit", number(b.toFileUnits(l.acceleration))},
                        {"torque_limit", number(l.torque)}});
    }
    j["joints"] = std::move(joints);
  }
  return j;
}

}  // namespace mmmsim::validate
