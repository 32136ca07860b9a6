#include <cmath>

#include "mmmsim/validate/dynamics_track.hpp"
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

/// The `dynamics` object: what the inverse-dynamics pass found (check --dynamics).
Json dynamicsJson(const CheckResult& result, const CheckInput& in) {
  const DynamicsTrack& d = *result.dynamics;
  const Trajectory& t = *in.trajectory;
  const DynamicsPeaks p = dynamicsPeaks(d, *in.limits);
  Json j;
  j["frames_computed"] = p.frames_computed;
  j["peak_torque_ratio"] = number(p.peak_torque_ratio);
  j["peak_torque_joint"] = p.peak_torque_joint >= 0 ? Json(t.joints[static_cast<size_t>(p.peak_torque_joint)].name) : Json(nullptr);
  j["peak_torque_frame"] = p.peak_torque_frame >= 0 ? Json(p.peak_torque_frame) : Json(nullptr);
  Json per_joint = Json::object();
  for (int c = 0; c < t.jointCount(); ++c)
    if (std::isfinite(in.limits->joint[static_cast<size_t>(c)].torque)) per_joint[t.joints[static_cast<size_t>(c)].name] = number(p.peak_torque_ratio_per_joint[static_cast<size_t>(c)]);
  j["peak_torque_ratio_per_joint"] = std::move(per_joint);
  Json ratio = Json::array();
  for (int k = 0; k < t.frameCount(); ++k) ratio.push_back(number(d.peak_torque_ratio[k]));
  j["peak_torque_ratio_per_frame"] = std::move(ratio);
  if (d.legged) {
    const models::DynamicsThresholds& th = in.options->dynamics_thresholds ? *in.options->dynamics_thresholds : in.ground->dynamics;
    j["thresholds"] = {{"cop_margin_mm", th.cop_margin_mm}, {"flight_force_fraction", th.flight_force_fraction}};
    j["mass_kg"] = d.mass_kg;
    j["min_cop_margin_mm"] = number(p.min_cop_inside_m * 1e3);
    j["min_cop_margin_frame"] = p.min_cop_inside_frame >= 0 ? Json(p.min_cop_inside_frame) : Json(nullptr);
    Json margin = Json::array();
    for (int k = 0; k < t.frameCount(); ++k) margin.push_back(number(d.cop_inside_m[k] * 1e3));
    j["cop_margin_mm_per_frame"] = std::move(margin);
  }
  return j;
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
  if (result.dynamics && t && in.limits && in.options) j["dynamics"] = dynamicsJson(result, in);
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
