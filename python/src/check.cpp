// check and adapt: validate::checkOnRobot and adapt::adaptMotion, with the reports the CLI
// writes (`check --report`, `adapt --report`) as Python dicts.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "mmmsim/converters/robot_motion.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/validate/adapt/adapt.hpp"
#include "mmmsim/validate/adapt/adapt_report.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/report.hpp"
#include "py_motion.hpp"

namespace mmmsim::python {
namespace {

/// The checker's settings from keyword arguments (the CLI's check options, with units in the
/// names). A margin given explicitly beats the profile's per-joint margins, as --margin does.
struct Thresholds {
  std::optional<double> margin_rad, margin_m;
  validate::CheckOptions options;
  std::string profile;
  py::object start;

  validate::RobotCheckSettings settings(const validate::Robot& robot) const {
    validate::RobotCheckSettings s;
    s.options = options;
    if (margin_rad) s.options.limit_margin_rad = *margin_rad;
    if (margin_m) s.options.limit_margin_m = *margin_m;
    s.margin_overrides_profile = margin_rad || margin_m;
    if (!profile.empty()) s.profile = models::RobotProfile::load(profile);
    if (py::isinstance<py::str>(start) || py::isinstance(start, py::module_::import("os").attr("PathLike")))
      s.start = readMotionText(py::str(start).cast<std::string>(), robot.layout);
    else if (!start.is_none())
      s.start = asMotion(start, robot.layout)->motion;
    return s;
  }
};

std::shared_ptr<const validate::Robot> robotOf(const std::string& robot, const std::string& model, const std::string& robot_mjcf) {
  if (model.empty()) return validate::robotByNameAndMjcf(robot, robot_mjcf);
  if (!robot_mjcf.empty()) throw UsageError("robot_mjcf goes with robot=NAME, not with model");
  return validate::robotFromMjcfFile(model);
}

/// What one check made, kept alive for its reports (RobotCheck::input() points into it).
struct PyCheck {
  Motion motion;  ///< on the robot (robot layout, file units)
  std::unique_ptr<validate::RobotCheck> check;
  validate::ReportInfo info;

  nlohmann::ordered_json json() const { return validate::reportJson(check->result, check->input(), info); }
};

/// The motion on the robot: arrays are in the robot's layout (or `layout`); an MMM motion goes
/// through f2 as `check --from mmm` does. Returns the layout it was given in.
Motion onRobot(const py::object& motion, const py::object& t_ms, const std::string& layout, const validate::Robot& robot,
               std::string& read_as, std::string& source) {
  if (!layout.empty() && layout != "mmm" && layout != robot.layout->name())
    throw UsageError("layout must be mmm or the robot's (" + robot.layout->name() + "), not '" + layout + "'");
  const PyMotionPtr in = asMotion(motion, layout.empty() || layout == robot.layout->name() ? robot.layout : mmmLayout(), t_ms);
  read_as = in->motion.layout->name();
  source = in->source;
  py::gil_scoped_release release;
  return converters::motionOnRobot(in->motion, robot.layout, robot.description ? &*robot.description : nullptr, robot.name);
}

PyCheck check(const py::object& motion, const std::string& robot_name, const std::string& model, const std::string& robot_mjcf,
              const std::string& layout, const py::object& t_ms, const Thresholds& thresholds, const std::optional<std::string>& name) {
  const auto robot = robotOf(robot_name, model, robot_mjcf);
  std::string read_as, source;
  PyCheck out;
  out.motion = onRobot(motion, t_ms, layout, *robot, read_as, source);
  const validate::RobotCheckSettings settings = thresholds.settings(*robot);
  {
    py::gil_scoped_release release;
    out.check = std::make_unique<validate::RobotCheck>(validate::checkOnRobot(robot, out.motion, settings));
  }
  out.info = {robot->name, name.value_or(source), read_as == robot->layout->name() ? "" : read_as, MMMSIM_VERSION};
  return out;
}

struct PyAdapt {
  adapt::AdaptResult result;
  adapt::AdaptOptions options;
  adapt::AdaptReportInfo info;
};

PyAdapt adaptMotion(const py::object& motion, const std::string& robot_name, const std::string& robot_mjcf, double height_m,
                    const py::object& t_ms, const std::string& timing, double filter_hz, int filter_order, double buffer_mm, int max_rounds,
                    bool retarget, const Thresholds& thresholds, const std::optional<std::string>& name) {
  const auto robot = validate::robotByNameAndMjcf(robot_name, robot_mjcf);
  const PyMotionPtr in = asMotion(motion, mmmLayout(), t_ms);
  if (timing != "stretch" && timing != "keep") throw UsageError("timing is stretch or keep, not '" + timing + "'");
  PyAdapt out;
  adapt::AdaptOptions& o = out.options;
  o.filter.cutoff_hz = filter_hz;
  o.filter.order = filter_order;
  o.retarget = retarget;
  o.retarget_options.buffer_m = buffer_mm * 1e-3;
  o.timing = timing == "keep" ? adapt::TimingMode::Keep : adapt::TimingMode::Stretch;
  o.max_rounds = max_rounds;
  o.check = thresholds.settings(*robot);
  o.mmm_height_m = height_m;
  {
    py::gil_scoped_release release;
    out.result = adapt::adaptMotion(in->motion, robot, o);
  }
  out.info = {robot->name, name.value_or(in->source), "", thresholds.profile, MMMSIM_VERSION};
  return out;
}

}  // namespace

void bindCheck(py::module_& m) {
  py::class_<PyCheck>(m, "CheckResult")
      .def_property_readonly("passed", [](const PyCheck& c) { return c.check->result.pass; })
      .def("report_json", [](const PyCheck& c) { return c.json().dump(2) + "\n"; }, "the JSON report as `check --report` writes it")
      .def("to_dict", [](const PyCheck& c) { return toPython(c.json()); })
      .def("summary", [](const PyCheck& c, int worst) {
             return validate::formatSummary(c.check->result, c.check->input(), c.info, static_cast<size_t>(std::max(0, worst)));
           }, py::arg("worst") = 5)
      .def("html", [](const PyCheck& c) { return validate::formatReportHtml(c.check->result, c.check->input(), c.info); },
           "the self-contained HTML report (without the rendered worst frame)")
      .def_property_readonly("motion", [](const PyCheck& c) { return wrap(c.motion, c.info.motion); },
                             "the trajectory as checked: robot layout, mm / rad / ms (f2's output for an MMM motion)");

  py::class_<PyAdapt>(m, "AdaptResult")
      .def_property_readonly("passed", [](const PyAdapt& a) { return a.result.pass; })
      .def_property_readonly("output", [](const PyAdapt& a) -> py::object {
        if (!a.result.pass) return py::none();
        return py::cast(wrap(a.result.output));
      })
      .def_property_readonly("f2_raw", [](const PyAdapt& a) { return wrap(a.result.f2_raw); })
      .def("to_dict", [](const PyAdapt& a) { return toPython(adapt::adaptReportJson(a.result, a.options, a.info)); })
      .def("summary", [](const PyAdapt& a) { return adapt::adaptSummary(a.result, a.options, a.info); });

  auto thresholds = [](std::optional<double> margin_rad, std::optional<double> margin_m, double jump_rad, double jump_m, double clearance_mm,
                       double collision_step_rad, double start_tolerance_rad, double timestamp_tolerance, bool between_frames,
                       const std::string& profile, const py::object& start) {
    Thresholds t;
    t.margin_rad = margin_rad;
    t.margin_m = margin_m;
    t.options.jump_rad = jump_rad;
    t.options.jump_m = jump_m;
    t.options.clearance_mm = clearance_mm;
    t.options.collision_step_rad = collision_step_rad;
    t.options.start_tolerance_rad = start_tolerance_rad;
    t.options.timestamp_tolerance = timestamp_tolerance;
    t.options.check_between_frames = between_frames;
    t.profile = profile;
    t.start = start;
    return t;
  };
  const validate::CheckOptions d;
  m.def(
      "check",
      [thresholds](const py::object& motion, const std::string& robot, const std::string& model, const std::string& robot_mjcf,
                   const std::string& profile, const py::object& start, const std::string& layout, const py::object& t_ms,
                   const std::optional<std::string>& name, std::optional<double> margin_rad, std::optional<double> margin_m, double jump_rad,
                   double jump_m, double clearance_mm, double collision_step_rad, double start_tolerance_rad, double timestamp_tolerance,
                   bool between_frames, bool dynamics) {
        Thresholds t = thresholds(margin_rad, margin_m, jump_rad, jump_m, clearance_mm, collision_step_rad, start_tolerance_rad,
                                  timestamp_tolerance, between_frames, profile, start);
        t.options.dynamics = dynamics;  // check --dynamics
        return check(motion, robot, model, robot_mjcf, layout, t_ms, t, name);
      },
      py::arg("motion"), py::arg("robot") = "armar3", py::kw_only(), py::arg("model") = "", py::arg("robot_mjcf") = "",
      py::arg("profile") = "", py::arg("start") = py::none(), py::arg("layout") = "", py::arg("t_ms") = py::none(), py::arg("name") = py::none(),
      py::arg("margin_rad") = py::none(), py::arg("margin_m") = py::none(), py::arg("jump_rad") = d.jump_rad, py::arg("jump_m") = d.jump_m,
      py::arg("clearance_mm") = d.clearance_mm, py::arg("collision_step_rad") = d.collision_step_rad,
      py::arg("start_tolerance_rad") = d.start_tolerance_rad, py::arg("timestamp_tolerance") = d.timestamp_tolerance,
      py::arg("between_frames") = d.check_between_frames, py::arg("dynamics") = d.dynamics);

  m.def(
      "adapt",
      [thresholds](const py::object& motion, const std::string& robot, const std::string& robot_mjcf, double height_m, const py::object& t_ms,
                   const std::string& timing, double filter_hz, int filter_order, double buffer_mm, int max_rounds, bool retarget,
                   const std::string& profile, const py::object& start, const std::optional<std::string>& name, std::optional<double> margin_rad,
                   std::optional<double> margin_m, double jump_rad, double jump_m, double clearance_mm, double collision_step_rad,
                   double start_tolerance_rad, double timestamp_tolerance, bool between_frames, bool dynamics) {
        Thresholds t = thresholds(margin_rad, margin_m, jump_rad, jump_m, clearance_mm, collision_step_rad, start_tolerance_rad,
                                  timestamp_tolerance, between_frames, profile, start);
        t.options.dynamics = dynamics;  // adapt --dynamics: planned and checked with the dynamics checks
        return adaptMotion(motion, robot, robot_mjcf, height_m, t_ms, timing, filter_hz, filter_order, buffer_mm, max_rounds, retarget, t, name);
      },
      py::arg("motion"), py::arg("robot") = "armar3", py::kw_only(), py::arg("robot_mjcf") = "", py::arg("height_m") = kDefaultBodyHeight_m,
      py::arg("t_ms") = py::none(), py::arg("timing") = "stretch",
      py::arg("filter_hz") = 6.0, py::arg("filter_order") = 4, py::arg("buffer_mm") = 2.0, py::arg("max_rounds") = adapt::AdaptOptions{}.max_rounds,
      py::arg("retarget") = true, py::arg("profile") = "", py::arg("start") = py::none(), py::arg("name") = py::none(),
      py::arg("margin_rad") = py::none(), py::arg("margin_m") = py::none(), py::arg("jump_rad") = d.jump_rad, py::arg("jump_m") = d.jump_m,
      py::arg("clearance_mm") = d.clearance_mm, py::arg("collision_step_rad") = d.collision_step_rad,
      py::arg("start_tolerance_rad") = d.start_tolerance_rad, py::arg("timestamp_tolerance") = d.timestamp_tolerance,
      py::arg("between_frames") = d.check_between_frames, py::arg("dynamics") = d.dynamics);
}

}  // namespace mmmsim::python
