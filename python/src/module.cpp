// The _voxface extension: the runtime API (libvoxface) for Python. The package's __init__.py
// re-exports it and adds track(), which loads the training library only when called. Also
// voxface.Error and the mapping of C++ exceptions to it.
#include <exception>
#include <string>

#include "bindings.h"

namespace voxface::python {

std::string Describe(const std::exception& e) {
  // The public API lets out only voxface::Error, whose what() is already the one line with its
  // context chained; anything else (bad_alloc aside) is described by its own what().
  return e.what();
}

void BindErrors(py::module_& m) {
  // A RuntimeError subclass, so `except RuntimeError` callers keep working; the message is the
  // library's one line ("x.wav: not an audio file ..."), never a C++ type name or a trace.
  static py::exception<Error>& error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  error.doc() = "Bad input, a missing or corrupt file, or an invalid option; the message names it.";
}

namespace {

LogLevel ParseLevel(const std::string& level) {
  if (level == "quiet") return LogLevel::kQuiet;
  if (level == "info") return LogLevel::kInfo;
  if (level == "debug") return LogLevel::kDebug;
  throw py::value_error("set_log_level: '" + level + "' must be 'quiet', 'info' or 'debug'");
}

}  // namespace
}  // namespace voxface::python

PYBIND11_MODULE(_voxface, m) {
  namespace vp = voxface::python;
  m.doc() = "voxface: voice-driven facial animation (Brand & Shan, TR-98-20); see docs/python.md";
  vp::BindErrors(m);
  vp::BindModel(m);
  vp::BindStream(m);
  vp::BindMotion(m);
  vp::BindFeatures(m);
  m.attr("__version__") = voxface::Version();
  // Progress messages go to stderr as in the CLI; a Python callback would need the GIL inside
  // the released sections, so only the level is offered.
  m.def("set_log_level", [](const std::string& level) { voxface::SetLogLevel(vp::ParseLevel(level)); },
        pybind11::arg("level"), "'quiet', 'info' (default) or 'debug': how much goes to stderr.");
}
