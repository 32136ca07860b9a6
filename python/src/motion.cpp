// Motion, read_motion, write_motion, layouts: the motion files of every format the CLI reads and
// writes (converters/motion_io), with the frames as a NumPy view.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>

#include "mmmsim/converters/layout_names.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "py_motion.hpp"

namespace mmmsim::python {

using namespace mmmsim::converters;

PyMotionPtr wrap(Motion motion, std::string source) {
  auto p = std::make_shared<PyMotion>();
  p->motion = std::move(motion);
  p->source = std::move(source);
  return p;
}

PyMotionPtr asMotion(const py::handle& obj, const LayoutPtr& layout, const py::object& t_ms) {
  if (py::isinstance<PyMotion>(obj)) {
    if (!t_ms.is_none()) throw UsageError("t_ms is given by the Motion; pass it only with an array");
    return obj.cast<PyMotionPtr>();
  }
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Array q = Array::ensure(obj);
  if (!q) throw UsageError("expected a Motion or a frames × DoF array of numbers");
  if (q.ndim() != 2 || q.shape(1) != layout->dof())
    throw UsageError("expected a frames × " + std::to_string(layout->dof()) + " array (" + layout->name() + " layout), got shape " +
                     py::str(py::tuple(py::cast(std::vector<py::ssize_t>(q.shape(), q.shape() + q.ndim())))).cast<std::string>());
  Motion m(layout, static_cast<int>(q.shape(0)));
  if (q.size() > 0) std::memcpy(m.frames.data(), q.data(), sizeof(double) * static_cast<size_t>(q.size()));
  if (t_ms.is_none()) {
    for (int f = 0; f < m.frameCount(); ++f) m.timestamps_ms[static_cast<size_t>(f)] = 10.0 * f;
  } else {
    const Array t = Array::ensure(t_ms);
    if (!t || t.ndim() != 1 || t.shape(0) != m.frameCount())
      throw UsageError("t_ms must hold one timestamp per frame (" + std::to_string(m.frameCount()) + ")");
    std::memcpy(m.timestamps_ms.data(), t.data(), sizeof(double) * static_cast<size_t>(t.size()));
  }
  return wrap(std::move(m));
}

py::object toPython(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

namespace {

// Views into the motion that keep the Python object (and so the frames) alive.
py::array framesView(py::object self) {
  Motion& m = self.cast<PyMotion&>().motion;
  const auto rows = static_cast<py::ssize_t>(m.frameCount()), cols = static_cast<py::ssize_t>(m.dof());
  return py::array_t<double>({rows, cols}, {cols * static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                             m.frames.data(), self);
}
py::array timesView(py::object self) {
  Motion& m = self.cast<PyMotion&>().motion;
  return py::array_t<double>({static_cast<py::ssize_t>(m.timestamps_ms.size())}, {static_cast<py::ssize_t>(sizeof(double))},
                             m.timestamps_ms.data(), self);
}

void warn(const std::filesystem::path& path, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) {
    const std::string text = path.string() + ": " + w;
    if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 2) != 0) throw py::error_already_set();
  }
}

FormatOptions formatOptions(const std::string& layout, const std::string& bvh_mapping, const std::string& bvh_unit,
                            std::optional<double> height_m, std::optional<double> mass_kg) {
  FormatOptions o;
  o.layout = layout;
  o.bvh_mapping = bvh_mapping;
  o.bvh_unit = bvh_unit;
  o.height_m = height_m;
  o.mass_kg = mass_kg;
  return o;
}

}  // namespace

void bindMotion(py::module_& m) {
  py::class_<PyMotion, PyMotionPtr>(m, "Motion", R"doc(A motion: one configuration vector per frame in a joint layout.

q      frames × DoF float64 array, a view of the motion's own memory (no copy): translations in
       mm, angles in rad, columns in the layout's order (joint_names).
t_ms   one timestamp per frame [ms], strictly increasing.
layout the layout's name: "mmm" (52, the KIT MMM reference model in the seed's order),
       "hmc" (14, the markerless tracker's model), "armar3" (27, MJCF qpos order), "task6d".

Motion(q, t_ms=None, layout="mmm") copies q (frames × DoF) once; t_ms None means 0, 10, 20 … ms.)doc")
      .def(py::init([](const py::object& q, const py::object& t_ms, const std::string& layout) {
             return asMotion(q, layoutByName(layout), t_ms);
           }),
           py::arg("q"), py::arg("t_ms") = py::none(), py::arg("layout") = "mmm")
      .def_property(
          "q", [](py::object self) { return framesView(self); },
          [](PyMotion& self, const py::array_t<double, py::array::c_style | py::array::forcecast>& q) {
            Motion& mo = self.motion;
            if (q.ndim() != 2 || q.shape(0) != mo.frameCount() || q.shape(1) != mo.dof())
              throw UsageError("q must keep its shape (" + std::to_string(mo.frameCount()) + " × " + std::to_string(mo.dof()) +
                               "); make a new Motion for another frame count");
            std::memcpy(mo.frames.data(), q.data(), sizeof(double) * static_cast<size_t>(q.size()));
          },
          "frames × DoF float64 view (mm, rad; columns = joint_names)")
      .def_property_readonly("t_ms", &timesView, "timestamps [ms], one per frame (a view)")
      .def_property_readonly("layout", [](const PyMotion& s) { return s.motion.layout->name(); }, "layout name")
      .def_property_readonly("joint_names", [](const PyMotion& s) { return s.motion.layout->componentNames(); },
                             "one name per column of q: the MJCF joint that carries it (e.g. 'LSx_joint', 'Shoulder_1_L')")
      .def_property_readonly("translation_columns",
                             [](const PyMotion& s) {
                               std::vector<bool> t;
                               for (int i = 0; i < s.motion.dof(); ++i) t.push_back(s.motion.layout->componentKind(i) == JointKind::Translation);
                               return t;
                             },
                             "per column: True for translations (mm), False for rotations (rad)")
      .def_readwrite("source", &PyMotion::source, "the file it was read from ('' when made in Python); check reports name it")
      .def_property_readonly("frame_count", [](const PyMotion& s) { return s.motion.frameCount(); })
      .def_property_readonly("dof", [](const PyMotion& s) { return s.motion.dof(); })
      .def_property_readonly("duration_ms", [](const PyMotion& s) { return s.motion.durationMs(); })
      .def("__len__", [](const PyMotion& s) { return s.motion.frameCount(); })
      .def("copy", [](const PyMotion& s) { return wrap(s.motion, s.source); }, "a deep copy")
      .def("to_text", [](const PyMotion& s) { return formatMotionText(s.motion); }, "the seed's text format, as write_motion writes it")
      .def("__repr__", [](const PyMotion& s) {
        return "<mmmsim.Motion " + s.motion.layout->name() + ": " + std::to_string(s.motion.frameCount()) + " frames × " +
               std::to_string(s.motion.dof()) + " DoF" + (s.source.empty() ? "" : ", from " + s.source) + ">";
      });

  m.def(
      "read_motion",
      [](const std::filesystem::path& path, const std::string& format, const std::string& layout, const std::string& bvh_mapping,
         const std::string& bvh_unit, std::optional<double> height_m, const std::string& kit_motion) {
        FormatOptions o = formatOptions(layout, bvh_mapping, bvh_unit, height_m, std::nullopt);
        o.kit_motion = kit_motion;
        MotionRead r;
        {
          py::gil_scoped_release release;
          r = readMotionAnyDetailed(path, motionFormatByName(format), o);
        }
        warn(path, r.warnings);
        return wrap(std::move(r.motion), path.string());
      },
      py::arg("path"), py::kw_only(), py::arg("format") = "auto", py::arg("layout") = "mmm", py::arg("bvh_mapping") = "",
      py::arg("bvh_unit") = "", py::arg("height_m") = py::none(), py::arg("kit_motion") = "");

  m.def(
      "write_motion",
      [](const std::filesystem::path& path, const PyMotion& motion, const std::string& format, const std::string& bvh_unit,
         std::optional<double> height_m, std::optional<double> mass_kg, const std::string& kit_name) {
        FormatOptions o = formatOptions(motion.motion.layout->name(), "", bvh_unit, height_m, mass_kg);
        o.kit_name = kit_name;
        std::vector<std::string> warnings;
        {
          py::gil_scoped_release release;
          warnings = writeMotionAnyDetailed(path, motion.motion, motionFormatByName(format), o);
        }
        warn(path, warnings);
      },
      py::arg("path"), py::arg("motion"), py::kw_only(), py::arg("format") = "auto", py::arg("bvh_unit") = "",
      py::arg("height_m") = py::none(), py::arg("mass_kg") = py::none(), py::arg("kit_name") = "mmmsim");

  m.def("layout_names", &layoutNames);
  m.def("joint_names", [](const std::string& layout) { return layoutByName(layout)->componentNames(); }, py::arg("layout"));
}

}  // namespace mmmsim::python
