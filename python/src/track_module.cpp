// The _voxface_track extension: voxface.track(video) over the internal tracker API
// (track/track_video.h), as `voxface track VIDEO -o t.csv` runs it. A module of its own, linked
// to libvoxface_train (OpenCV, dlib, FFmpeg video), so `import voxface` does not load them.
#include <exception>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/error.h"
#include "track/track_video.h"
#include "voxface/voxface.hpp"

namespace py = pybind11;

namespace {

// T x P matrices as one T x P x 2 array of (a, b) pairs.
py::array_t<double> Pairs(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  py::array_t<double> out({static_cast<py::ssize_t>(a.rows()), static_cast<py::ssize_t>(a.cols()), py::ssize_t{2}});
  auto o = out.mutable_unchecked<3>();
  for (Eigen::Index t = 0; t < a.rows(); ++t)
    for (Eigen::Index p = 0; p < a.cols(); ++p) {
      o(t, p, 0) = a(t, p);
      o(t, p, 1) = b(t, p);
    }
  return out;
}

py::array_t<double> Matrix(const Eigen::MatrixXd& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto o = out.mutable_unchecked<2>();
  for (Eigen::Index t = 0; t < m.rows(); ++t)
    for (Eigen::Index p = 0; p < m.cols(); ++p) o(t, p) = m(t, p);
  return out;
}

py::dict Track(const std::string& video, const std::string& tracker, int threads, const py::object& error) {
  vox::track::TrackVideoOptions options;
  options.tracker = tracker;
  options.follow.threads = threads;
  vox::track::Tracks tr;
  std::string message;
  {
    py::gil_scoped_release release;
    try {
      options.Validate();
      tr = vox::track::TrackVideo(video, options);
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      // The same one line the CLI prints ("x.mpg: no face found ..."), raised below as
      // voxface.Error once the GIL is held again.
      message = dynamic_cast<const voxface::Error*>(&e) ? e.what() : vox::DescribeException(e);
    }
  }
  if (!message.empty()) {
    PyErr_SetString(error.ptr(), message.c_str());
    throw py::error_already_set();
  }
  py::dict d;
  d["names"] = tr.names;
  d["fps"] = tr.fps;
  d["times"] = py::array_t<double>(static_cast<py::ssize_t>(tr.time_s.size()), tr.time_s.data());
  d["points"] = Pairs(tr.x, tr.y);
  d["registered"] = Pairs(tr.rx, tr.ry);
  d["confidence"] = Matrix(tr.conf);
  py::list edges;  // (a, b) point-index pairs
  for (const vox::MeshEdge& e : tr.edges) edges.append(py::make_tuple(e.a, e.b));
  d["edges"] = edges;
  return d;
}

}  // namespace

PYBIND11_MODULE(_voxface_track, m) {
  m.doc() = "voxface.track: facial points in a video (libvoxface_train); see docs/python.md";
  // voxface.Error is the runtime module's class: one exception type for the whole package.
  const py::object error = py::module_::import("voxface._voxface").attr("Error");
  m.def(
      "track",
      [error](const py::object& video, const std::string& tracker, int threads) {
        const std::string path = py::str(py::module_::import("os").attr("fspath")(video));
        return Track(path, tracker, threads, error);
      },
      py::arg("video"), py::arg("tracker") = "dlib", py::arg("threads") = 1,
      "dict(names, fps, times, points T x P x 2, registered T x P x 2, confidence T x P, edges).");
}
