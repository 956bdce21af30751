// The _voxface_track extension: voxface.track(video) over the public training API
// (voxface::Track, include/voxface/train.hpp), as `voxface track VIDEO -o t.csv` runs it. A
// module of its own, linked to libvoxface_train (OpenCV, dlib, FFmpeg video), so `import voxface`
// does not load them.
#include <map>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "voxface/train.hpp"

namespace py = pybind11;

namespace {

// T x P x 2 of (get(t, p, 0), get(t, p, 1)), or T x P when `pairs` is false.
template <typename Get>
py::array_t<double> Array(const voxface::Tracks& tr, bool pairs, Get get) {
  const auto t_n = static_cast<py::ssize_t>(tr.frames());
  const auto p_n = static_cast<py::ssize_t>(tr.point_count());
  py::array_t<double> out = pairs ? py::array_t<double>({t_n, p_n, py::ssize_t{2}}) : py::array_t<double>({t_n, p_n});
  double* o = out.mutable_data();
  for (int t = 0; t < tr.frames(); ++t)
    for (int p = 0; p < tr.point_count(); ++p)
      for (int c = 0; c < (pairs ? 2 : 1); ++c) *o++ = get(t, p, c);
  return out;
}

py::dict Track(const std::string& video, const std::map<std::string, std::string>& settings, const py::object& error) {
  voxface::Tracks tr;
  std::string message;
  {
    py::gil_scoped_release release;
    try {
      voxface::TrackOptions options;
      for (const auto& [key, value] : settings) options.Set(key, value);
      tr = voxface::Track(video, options);
    } catch (const voxface::Error& e) {
      // The same one line the CLI prints ("x.mpg: no face found ..."), raised below as
      // voxface.Error once the GIL is held again.
      message = e.what();
    }
  }
  if (!message.empty()) {
    PyErr_SetString(error.ptr(), message.c_str());
    throw py::error_already_set();
  }
  py::dict d;
  d["names"] = tr.point_names();
  d["fps"] = tr.fps();
  py::array_t<double> times(static_cast<py::ssize_t>(tr.frames()));
  for (int t = 0; t < tr.frames(); ++t) times.mutable_at(t) = tr.time(t);
  d["times"] = times;
  d["points"] = Array(tr, true, [&](int t, int p, int c) { return c ? tr.y(t, p) : tr.x(t, p); });
  d["registered"] =
      Array(tr, true, [&](int t, int p, int c) { return c ? tr.registered_y(t, p) : tr.registered_x(t, p); });
  d["confidence"] = Array(tr, false, [&](int t, int p, int) { return tr.confidence(t, p); });
  py::list edges;  // (a, b) point-index pairs
  for (const auto& [a, b] : tr.edges()) edges.append(py::make_tuple(a, b));
  d["edges"] = edges;
  return d;
}

// A keyword's value as the text TrackOptions::Set parses (True -> "true", 3 -> "3").
std::string OptionText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  return py::str(value);
}

}  // namespace

PYBIND11_MODULE(_voxface_track, m) {
  m.doc() = "voxface.track: facial points in a video (libvoxface_train); see docs/python.md";
  // voxface.Error is the runtime module's class: one exception type for the whole package.
  const py::object error = py::module_::import("voxface._voxface").attr("Error");
  m.def(
      "track",
      [error](const py::object& video, const py::dict& options) {
        const std::string path = py::str(py::module_::import("os").attr("fspath")(video));
        std::map<std::string, std::string> settings;
        for (const auto& [key, value] : options) settings[py::str(key)] = OptionText(value);
        return Track(path, settings, error);
      },
      py::arg("video"), py::arg("options"),
      "dict(names, fps, times, points T x P x 2, registered T x P x 2, confidence T x P, edges).");
  m.def("option_keys", [] {
    std::vector<std::string> keys;
    for (const voxface::OptionInfo& o : voxface::TrackOptions::Describe()) keys.push_back(o.key);
    return keys;
  });
}
