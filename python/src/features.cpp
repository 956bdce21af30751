// voxface.features(path): the model-free feature table of `voxface features INPUT -o x.csv` with
// its default options (voxface::ExtractFeatures): the default groups at 25 fps, one row per
// video frame, no deltas, no normalisation, 16 kHz analysis.
#include <string>
#include <utility>

#include <pybind11/stl.h>

#include "bindings.h"
#include "voxface/features.hpp"

namespace voxface::python {

void BindFeatures(py::module_& m) {
  m.def(
      "features",
      [](const py::object& path_like) {
        const std::string path = py::str(py::module_::import("os").attr("fspath")(path_like));
        FeatureTable t = Guarded([&] { return ExtractFeatures(path); });
        const auto rows = static_cast<py::ssize_t>(t.rows());
        const auto cols = static_cast<py::ssize_t>(t.columns.size());
        py::array_t<double> values({rows, cols});
        std::copy(t.values.begin(), t.values.end(), values.mutable_data());
        return py::make_tuple(t.columns, std::move(values));
      },
      py::arg("path"),
      "(names, T x D float64 array): the audio features `voxface features` writes (default options).");
}

}  // namespace voxface::python
