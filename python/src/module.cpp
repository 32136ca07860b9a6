// _mmmsim: the C++ part of the Python package `mmmsim` (python/mmmsim/ re-exports it with
// docstrings and type stubs). Built over the libraries, never over the CLI.
#include <pybind11/pybind11.h>

#include "mmmsim/core/error.hpp"
#include "py_motion.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_mmmsim, m) {
  m.doc() = "mmmsim's C++ libraries for Python: motions as NumPy arrays, converters, the pre-flight check";
  m.attr("__version__") = MMMSIM_VERSION;
  // The CLI's two error kinds (exit 2), with the same message (file:line:col: …).
  py::register_exception<mmmsim::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<mmmsim::UsageError>(m, "UsageError", PyExc_ValueError);
  mmmsim::python::bindMotion(m);
  mmmsim::python::bindConverters(m);
  mmmsim::python::bindCheck(m);
  mmmsim::python::bindModels(m);
  mmmsim::python::bindRender(m);
}
