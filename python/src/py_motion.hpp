#pragma once
// The Python module's shared pieces: the Motion object Python sees (an mmmsim::Motion plus the
// file it came from), turning Python arguments into motions, and JSON → Python objects.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::python {

namespace py = pybind11;

/// A motion as Python holds it. `.q` and `.t_ms` are NumPy views of `motion` (no copy).
struct PyMotion {
  Motion motion;
  std::string source;  ///< the file it was read from, as given ("" when made in Python)
};
using PyMotionPtr = std::shared_ptr<PyMotion>;

/// `obj` as a motion: a Motion as it is, or a frames × DoF array (copied once, float64) in
/// `layout_for_arrays` with timestamps `t_ms` (None: 0, 10, 20, … ms, i.e. 100 Hz). Throws
/// UsageError for an array of the wrong shape or a t_ms of the wrong length.
PyMotionPtr asMotion(const py::handle& obj, const LayoutPtr& layout_for_arrays, const py::object& t_ms = py::none());

/// A new Python Motion that owns `motion` (moved, no copy of the frames).
PyMotionPtr wrap(Motion motion, std::string source = {});

/// nlohmann JSON → dict/list/float/… (through Python's json module, so numbers round-trip exactly).
py::object toPython(const nlohmann::ordered_json& j);

// One function per part of the module (module.cpp calls them).
void bindMotion(py::module_& m);
void bindConverters(py::module_& m);
void bindCheck(py::module_& m);
void bindModels(py::module_& m);
void bindRender(py::module_& m);

}  // namespace mmmsim::python
