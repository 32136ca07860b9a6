#include "mmmsim/validate/run_checks.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include "mmmsim/validate/acceleration_check.hpp"
#include "mmmsim/validate/balance_check.hpp"
#include "mmmsim/validate/dynamics_track.hpp"
#include "mmmsim/validate/floating_check.hpp"
#include "mmmsim/validate/foot_skating_check.hpp"
#include "mmmsim/validate/ground_penetration_check.hpp"
#include "mmmsim/validate/ground_track.hpp"
#include "mmmsim/validate/joint_limit_check.hpp"
#include "mmmsim/validate/jump_check.hpp"
#include "mmmsim/validate/nonfinite_check.hpp"
#include "mmmsim/validate/self_collision_check.hpp"
#include "mmmsim/validate/start_state_check.hpp"
#include "mmmsim/validate/timestamp_check.hpp"
#include "mmmsim/validate/torque_limit_check.hpp"
#include "mmmsim/validate/velocity_check.hpp"

namespace mmmsim::validate {

std::vector<std::unique_ptr<Check>> defaultChecks() {
  std::vector<std::unique_ptr<Check>> checks;
  checks.push_back(std::make_unique<NonFiniteCheck>());
  checks.push_back(std::make_unique<TimestampCheck>());
  checks.push_back(std::make_unique<StartStateCheck>());
  checks.push_back(std::make_unique<JointLimitCheck>());
  checks.push_back(std::make_unique<JumpCheck>());
  checks.push_back(std::make_unique<VelocityCheck>());
  checks.push_back(std::make_unique<AccelerationCheck>());
  checks.push_back(std::make_unique<SelfCollisionCheck>());
  return checks;
}

std::vector<std::unique_ptr<Check>> groundChecks() {
  std::vector<std::unique_ptr<Check>> checks;
  checks.push_back(std::make_unique<GroundPenetrationCheck>());
  checks.push_back(std::make_unique<FloatingCheck>());
  checks.push_back(std::make_unique<FootSkatingCheck>());
  return checks;
}

std::vector<std::unique_ptr<Check>> dynamicsChecks(bool legged) {
  std::vector<std::unique_ptr<Check>> checks;
  checks.push_back(std::make_unique<TorqueLimitCheck>());
  if (legged) checks.push_back(std::make_unique<BalanceCheck>());
  return checks;
}

namespace {

Violation checkError(ReasonCode failed, const std::string& what) {
  Violation v;
  v.code = ReasonCode::CheckError;
  v.detail = "error";
  v.message = std::string(codeName(failed)) + " check could not run: " + what;
  v.excess = INFINITY;
  return v;
}

void validateInput(const CheckInput& in) {
  if (!in.model || !in.trajectory || !in.limits || !in.options) throw std::invalid_argument("incomplete check input");
  const Trajectory& t = *in.trajectory;
  if (static_cast<int>(t.timestamps_ms.size()) != t.frameCount())
    throw std::invalid_argument("trajectory has " + std::to_string(t.frameCount()) + " frames but " +
                                std::to_string(t.timestamps_ms.size()) + " timestamps");
  if (static_cast<int>(t.joints.size()) != t.jointCount() || static_cast<int>(in.limits->joint.size()) != t.jointCount())
    throw std::invalid_argument("trajectory, joints and limits disagree in the number of joints");
  for (const JointBinding& b : t.joints)
    if (b.qpos_adr < 0 || b.qpos_adr >= in.model->nq) throw std::invalid_argument("joint " + b.name + " is not bound to qpos");
  if (t.frameCount() == 0) throw std::invalid_argument("the trajectory has no frames");
}

}  // namespace

CheckResult check(const CheckInput& input, std::span<const std::unique_ptr<Check>> checks) {
  CheckResult result;
  ViolationLog log;
  bool input_ok = true;
  try {
    validateInput(input);
  } catch (const std::exception& e) {
    input_ok = false;
    log.add(checkError(ReasonCode::CheckError, e.what()));
  }
  if (input_ok) {
    result.frames = input.trajectory->frameCount();
    // The ground checks share one pass over the trajectory. If it throws (e.g. a plane on a moving
    // body), each ground check meets the error itself and reports CHECK_ERROR.
    CheckInput shared = input;
    std::optional<GroundTrack> track;
    if (shared.ground && !shared.ground_track) {
      try {
        track = trackGround(*shared.model, *shared.trajectory, *shared.ground);
        shared.ground_track = &*track;
      } catch (const std::exception&) {
      }
    }
    // The same for the dynamics checks' inverse-dynamics pass, only when they are asked for.
    std::shared_ptr<DynamicsTrack> dynamics;
    if (shared.options->dynamics && !shared.dynamics_track) {
      try {
        dynamics = std::make_shared<DynamicsTrack>(trackDynamics(*shared.model, *shared.trajectory, *shared.limits, shared.ground));
        shared.dynamics_track = dynamics.get();
      } catch (const std::exception&) {
      }
    }
    result.dynamics = dynamics;
    for (const std::unique_ptr<Check>& c : checks) {
      try {
        c->run(shared, log);
      } catch (const std::exception& e) {
        log.add(checkError(c->code(), e.what()));
      } catch (...) {
        log.add(checkError(c->code(), "unknown error"));
      }
    }
  }
  result.checked_states = log.checkedStates();
  result.violations = log.finish();
  for (const Violation& v : result.violations) ++result.count_per_code[static_cast<size_t>(v.code)];
  result.pass = input_ok && result.violations.empty();
  return result;
}

CheckResult check(const CheckInput& input) {
  auto checks = defaultChecks();
  if (input.ground)
    for (std::unique_ptr<Check>& c : groundChecks()) checks.push_back(std::move(c));
  if (input.options && input.options->dynamics)
    for (std::unique_ptr<Check>& c : dynamicsChecks(input.ground != nullptr)) checks.push_back(std::move(c));
  return check(input, checks);
}

std::vector<const Violation*> worstViolations(const CheckResult& result, size_t count) {
  std::vector<const Violation*> out;
  for (const Violation& v : result.violations) out.push_back(&v);
  auto rank = [](const Violation* v) -> double {
    if (v->code == ReasonCode::CheckError || v->code == ReasonCode::NonFinite) return INFINITY;
    const double scale = std::abs(v->limit) > 1e-9 ? std::abs(v->limit) : 1.0;
    return v->excess / scale;
  };
  std::stable_sort(out.begin(), out.end(), [&](const Violation* a, const Violation* b) { return rank(a) > rank(b); });
  if (out.size() > count) out.resize(count);
  return out;
}

std::string siteName(const mjModel& model, int site_id) {
  if (site_id < 0 || site_id >= model.nsite) return "?";
  if (const char* n = mj_id2name(&model, mjOBJ_SITE, site_id); n && *n) return n;
  return "site#" + std::to_string(site_id);
}

std::string geomName(const mjModel& model, int geom_id) {
  if (geom_id < 0 || geom_id >= model.ngeom) return "?";
  if (const char* n = mj_id2name(&model, mjOBJ_GEOM, geom_id); n && *n) return n;
  const char* body = mj_id2name(&model, mjOBJ_BODY, model.geom_bodyid[geom_id]);
  return std::string(body && *body ? body : "body") + "#" + std::to_string(geom_id);
}

}  // namespace mmmsim::validate
