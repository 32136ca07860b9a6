// f1, f2 (and its inverse), f3 and the marker fit: whole motions in, whole motions out, one C++
// loop over the frames with the GIL released (the converters' own loops; no Python per frame).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/converters/f3_task6d.hpp"
#include "mmmsim/converters/layout_ranges.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "py_motion.hpp"

namespace mmmsim::python {
namespace {

using namespace mmmsim::converters;

/// The correspondence f2 uses without a profile, built once (the model build is the slow part).
std::shared_ptr<const ArmarCorrespondence> armarFor(const std::string& profile) {
  if (!profile.empty()) return kinematicArmarCorrespondence(profile);
  static const std::shared_ptr<const ArmarCorrespondence> plain = kinematicArmarCorrespondence();
  return plain;
}

models::ModelDescription kinematicMmm(double height_m, double mass_kg) {
  models::MmmParams p;
  p.height_m = height_m;
  p.mass_kg = mass_kg;
  p.allowed_collisions = false;  // kinematics only
  return models::buildMmm(p);
}

void requireLayout(const PyMotion& m, const LayoutPtr& layout, const char* what) {
  if (m.motion.layout->name() != layout->name())
    throw UsageError(std::string(what) + " takes a motion in the " + layout->name() + " layout, not " + m.motion.layout->name());
}

/// One NumPy array of `get(frame)` over the frames (per-frame flags and reports as arrays).
template <class T, class Get>
py::array perFrame(const std::vector<T>& frames, Get get) {
  using Value = decltype(get(frames.front()));
  py::array_t<Value> out(static_cast<py::ssize_t>(frames.size()));
  for (size_t f = 0; f < frames.size(); ++f) out.mutable_at(static_cast<py::ssize_t>(f)) = get(frames[f]);
  return out;
}

py::dict flagArrays(const std::vector<F2Flags>& flags) {
  py::dict d;
  d["out_of_limits"] = perFrame(flags, [](const F2Flags& x) { return x.out_of_limits; });
  d["clamped"] = perFrame(flags, [](const F2Flags& x) { return x.clamped; });
  d["ambiguous"] = perFrame(flags, [](const F2Flags& x) { return x.ambiguous; });
  d["singular"] = perFrame(flags, [](const F2Flags& x) { return x.singular; });
  d["heading_undefined"] = perFrame(flags, [](const F2Flags& x) { return x.heading_undefined; });
  d["marked"] = perFrame(flags, [](const F2Flags& x) { return x.marked(); });
  d["max_violation_rad"] = perFrame(flags, [](const F2Flags& x) { return x.max_violation_rad; });
  return d;
}

py::object f2(const py::object& motion, const py::object& t_ms, const std::string& profile, bool clamp, bool with_flags) {
  const PyMotionPtr in = asMotion(motion, mmmLayout(), t_ms);
  requireLayout(*in, mmmLayout(), "f2");
  const auto c = armarFor(profile);
  std::vector<F2Flags> flags;
  Motion out;
  {
    py::gil_scoped_release release;
    const MmmToArmar converter(c);
    if (clamp || with_flags) {
      flags.reserve(static_cast<size_t>(in->motion.frameCount()));
      out = converter.convert(in->motion, [&](int, double* row, F2Flags& f) {
        if (clamp) clampToRanges(*c, row, f);
        if (with_flags) flags.push_back(f);
      });
    } else {
      out = converter.convert(in->motion);
    }
  }
  py::object result = py::cast(wrap(std::move(out)));
  if (!with_flags) return result;
  return py::make_tuple(result, flagArrays(flags));
}

PyMotionPtr f2Inverse(const py::object& motion, const py::object& t_ms, const std::string& profile, double height_m, double mass_kg) {
  const PyMotionPtr in = asMotion(motion, models::armar3Layout(), t_ms);
  requireLayout(*in, models::armar3Layout(), "f2_inverse");
  const auto c = armarFor(profile);
  Motion out;
  {
    py::gil_scoped_release release;
    out = ArmarToMmm(c, kinematicMmm(height_m, mass_kg)).convert(in->motion);
  }
  return wrap(std::move(out));
}

PyMotionPtr f1(const py::object& motion, const py::object& t_ms) {
  const PyMotionPtr in = asMotion(motion, hmcLayout(), t_ms);
  requireLayout(*in, hmcLayout(), "f1");
  Motion out;
  {
    py::gil_scoped_release release;
    out = hmcToMmm(in->motion);
  }
  return wrap(std::move(out));
}

PyMotionPtr f1Projection(const py::object& motion, const py::object& t_ms, double height_m, double mass_kg) {
  const PyMotionPtr in = asMotion(motion, mmmLayout(), t_ms);
  requireLayout(*in, mmmLayout(), "f1_projection");
  Motion out;
  {
    py::gil_scoped_release release;
    out = mmmToHmc(in->motion, hmcProjectionRanges(kinematicMmm(height_m, mass_kg)));
  }
  return wrap(std::move(out));
}

py::object f3(const py::object& task, const py::object& t_ms, const py::object& torso, const std::string& side, const std::string& euler,
              double height_m, double mass_kg, bool with_reports) {
  const PyMotionPtr in = asMotion(task, task6dLayout(), t_ms);
  requireLayout(*in, task6dLayout(), "f3");
  PyMotionPtr torso_motion;
  if (!torso.is_none()) {
    torso_motion = asMotion(torso, mmmLayout());
    requireLayout(*torso_motion, mmmLayout(), "f3's torso");
  }
  F3Options options;
  if (side == "left") options.side = 0;
  else if (side == "right") options.side = 1;
  else throw UsageError("side must be left or right, not '" + side + "'");
  const std::optional<EulerSequence> seq = EulerSequence::parse(euler);
  if (!seq) throw UsageError("euler: unknown Euler sequence '" + euler + "' (e.g. ZYX, XZY, ZXZ)");
  options.euler = *seq;
  std::vector<F3FrameReport> reports;
  Motion out;
  {
    py::gil_scoped_release release;
    out = taskToMmm(in->motion, torso_motion ? &torso_motion->motion : nullptr, kinematicMmm(height_m, mass_kg), options, &reports);
  }
  py::object result = py::cast(wrap(std::move(out)));
  if (!with_reports) return result;
  py::dict d;
  d["reachable"] = perFrame(reports, [](const F3FrameReport& r) { return r.reachable; });
  d["outside_human_limits"] = perFrame(reports, [](const F3FrameReport& r) { return r.outside_human_limits; });
  d["position_error_mm"] = perFrame(reports, [](const F3FrameReport& r) { return r.position_error_mm; });
  d["orientation_error_rad"] = perFrame(reports, [](const F3FrameReport& r) { return r.orientation_error_rad; });
  return py::make_tuple(result, d);
}

py::object fit(const std::filesystem::path& c3d_path, const std::string& markerset, double height_m, bool calibrate, bool search_height,
               const std::string& solver, long first_frame, long last_frame, bool with_report) {
  markerfit::FitResult r;
  markerfit::MarkerSet set;
  {
    py::gil_scoped_release release;
    set = markerfit::loadMarkerSet(markerset);
    const c3d::Capture capture = c3d::readC3d(c3d_path);
    markerfit::FitOptions o;
    o.height_m = height_m;
    o.calibrate = calibrate;
    o.search_height = search_height;
    o.solver = markerfit::parseSolver(solver);
    o.first_frame = first_frame;
    o.last_frame = last_frame;
    r = markerfit::fitCapture(capture, set, o);
  }
  std::string report = with_report ? markerfit::fitReportJson(r, c3d_path.string(), set.name) : std::string();
  py::object motion = py::cast(wrap(std::move(r.motion), c3d_path.string()));
  if (!with_report) return motion;
  return py::make_tuple(motion, py::module_::import("json").attr("loads")(report));
}

}  // namespace

void bindConverters(py::module_& m) {
  m.def("f2", &f2, py::arg("motion"), py::kw_only(), py::arg("t_ms") = py::none(), py::arg("profile") = "", py::arg("clamp") = false,
        py::arg("flags") = false);
  m.def("f2_inverse", &f2Inverse, py::arg("motion"), py::kw_only(), py::arg("t_ms") = py::none(), py::arg("profile") = "",
        py::arg("height_m") = kDefaultBodyHeight_m, py::arg("mass_kg") = 70.0);
  m.def("f1", &f1, py::arg("motion"), py::kw_only(), py::arg("t_ms") = py::none());
  m.def("f1_projection", &f1Projection, py::arg("motion"), py::kw_only(), py::arg("t_ms") = py::none(),
        py::arg("height_m") = kDefaultBodyHeight_m, py::arg("mass_kg") = 70.0);
  m.def("f3", &f3, py::arg("task"), py::kw_only(), py::arg("t_ms") = py::none(), py::arg("torso") = py::none(), py::arg("side") = "right",
        py::arg("euler") = "ZYX", py::arg("height_m") = kDefaultBodyHeight_m, py::arg("mass_kg") = 70.0, py::arg("reports") = false);
  m.def("fit", &fit, py::arg("c3d"), py::kw_only(), py::arg("markerset"), py::arg("height_m") = 0.0, py::arg("calibrate") = true,
        py::arg("search_height") = true, py::arg("solver") = "lm", py::arg("first_frame") = -1L, py::arg("last_frame") = -1L,
        py::arg("report") = false);
}

}  // namespace mmmsim::python
