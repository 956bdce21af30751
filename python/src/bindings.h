// Shared by the _voxface extension's files (python/CMakeLists.txt): each Bind* adds one part of
// the API to the module; Guarded runs library code and turns its failures into voxface.Error.
#pragma once

#include <exception>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "voxface/voxface.hpp"

namespace voxface::python {

namespace py = pybind11;

void BindErrors(py::module_& m);
void BindModel(py::module_& m);
void BindMotion(py::module_& m);
void BindFeatures(py::module_& m);
void BindStream(py::module_& m);  // after BindModel: adds Model.stream

// The message of any exception the library lets out, as the CLI prints it (a voxface::Error's
// what() is one line with its context chained).
std::string Describe(const std::exception& e);

// Runs body() with the GIL released (the library calls back into Python only through callbacks
// that take the GIL themselves and re-raise their own exceptions: animate's progress), and
// rethrows anything but a voxface::Error as one, so Python sees voxface.Error with the
// one-line message that names the file. Only for code that touches no Python object.
template <typename Body>
auto Guarded(Body&& body) -> decltype(body()) {
  py::gil_scoped_release release;
  try {
    return body();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // pybind11 maps it to MemoryError
  } catch (const std::exception& e) {
    throw Error(Describe(e));
  }
}

// Audio handed over from Python as the float samples Animator::Animate takes: either a view of
// the caller's float32 C-contiguous array (kept alive by `owner`) or a converted copy.
struct Samples {
  py::object owner;
  std::vector<float> copy;
  const float* data = nullptr;
  std::size_t count = 0;  // floats, channels interleaved
  int channels = 1;
};

// 1-D (mono) or 2-D (frames x channels) numbers; throws TypeError / ValueError naming `what`.
Samples ToSamples(const py::object& array, const std::string& what);

// A Python int sample rate as the int the library takes; out of int range is a voxface.Error
// with the library's own wording rather than pybind11's overflow.
int ToRate(const py::object& rate, const std::string& what);

}  // namespace voxface::python
