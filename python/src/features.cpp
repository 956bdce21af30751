// voxface.features(path): the model-free feature table of `voxface features INPUT -o x.csv` with
// its default options (tools/voxface/features_cmd.cpp): the default groups at 25 fps, one row
// per video frame, no deltas, no normalisation, 16 kHz analysis.
#include <string>
#include <utility>

#include <pybind11/stl.h>

#include "audio/audio_source.h"
#include "audio/feature_pipeline.h"
#include "audio/frame_sink.h"
#include "bindings.h"

namespace voxface::python {
namespace {

struct Table {
  std::vector<std::string> columns;
  std::vector<double> times;
  Eigen::MatrixXd values;  // T x D
};

Table Extract(const std::string& path) {
  vox::audio::FeaturePipelineOptions options;  // the CLI's defaults
  options.Validate();
  auto source = vox::audio::OpenAudio(path, vox::audio::OpenAudioOptions{});
  vox::audio::FeatureTable table;
  vox::audio::ExtractFeatures(*source, options, &table);
  return Table{std::move(table.columns), std::move(table.times), std::move(table.values)};
}

}  // namespace

void BindFeatures(py::module_& m) {
  m.def(
      "features",
      [](const py::object& path_like) {
        const std::string path = py::str(py::module_::import("os").attr("fspath")(path_like));
        Table t = Guarded([&] { return Extract(path); });
        const auto rows = static_cast<py::ssize_t>(t.values.rows());
        const auto cols = static_cast<py::ssize_t>(t.values.cols());
        py::array_t<double> values({rows, cols});
        auto v = values.mutable_unchecked<2>();
        for (py::ssize_t r = 0; r < rows; ++r)
          for (py::ssize_t c = 0; c < cols; ++c) v(r, c) = t.values(r, c);
        return py::make_tuple(t.columns, std::move(values));
      },
      py::arg("path"),
      "(names, T x D float64 array): the audio features `voxface features` writes (default options).");
}

}  // namespace voxface::python
