// voxface.Motion: the synthesised frames as numpy arrays (copies: a Motion is immutable, and a
// copy outlives it safely), and writing it through the exporter registry.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <unistd.h>

#include <pybind11/stl.h>

#include "bindings.h"

namespace voxface::python {
namespace {

template <typename T>
py::array_t<T> Array(const std::vector<T>& v, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> Times(const Motion& x) {
  py::array_t<double> a(x.frames());
  for (int t = 0; t < x.frames(); ++t) a.mutable_at(t) = x.time(t);
  return a;
}

// The JSON exporter's exact bytes: written to a private temporary file and read back, so the
// text is the exporter's own (and an hour of motion is never built twice in memory).
py::bytes ToJson(const Motion& x) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
      ("voxface-py-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".json");
  std::string text = Guarded([&] {
    Export(x, tmp.string(), {}, "json");
    std::ifstream in(tmp, std::ios::binary);
    std::ostringstream all;
    all << in.rdbuf();
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    if (!in) throw Error(tmp.string() + ": could not read back the JSON just written");
    return all.str();
  });
  return py::bytes(text);
}

}  // namespace

void BindMotion(py::module_& m) {
  py::class_<Motion>(m, "Motion", "Synthesised facial motion: T frames of P named points.")
      .def_property_readonly("frames", &Motion::frames)
      .def("__len__", &Motion::frames)
      .def_property_readonly("fps", [](const Motion& x) { return x.fps().value(); })
      .def_property_readonly("fps_ratio", [](const Motion& x) { return py::make_tuple(x.fps().num, x.fps().den); })
      .def_property_readonly("point_names", &Motion::point_names)
      .def_property_readonly("points",
                             [](const Motion& x) { return Array(x.points(), {x.frames(), x.point_count(), 2}); },
                             "T x P x 2 float64: [t][p] = (x, y) in the model's face pixels.")
      .def_property_readonly("states", [](const Motion& x) { return Array(x.states(), {x.frames()}); })
      .def_property_readonly("confidence", [](const Motion& x) { return Array(x.confidences(), {x.frames()}); },
                             "P(state | the whole audio) per frame.")
      .def_property_readonly("times", &Times, "Frame t's time in seconds, t * fps.den / fps.num.")
      .def_property_readonly("coefficients",
                             [](const Motion& x) { return Array(x.coefficients(), {x.frames(), x.components()}); },
                             "T x K face-space trajectory (deviations from the rest face).")
      // The controls other tools read (docs/controls.md), frames x names.
      .def_property_readonly("blendshape_names", &Motion::blendshape_names)
      .def_property_readonly("blendshapes",
                             [](const Motion& x) {
                               return Array(x.blendshapes(), {x.frames(), static_cast<py::ssize_t>(x.blendshape_names().size())});
                             },
                             "T x 52 ARKit blendshape coefficients in [0, 1].")
      .def_property_readonly("undriven_blendshapes", &Motion::undriven_blendshapes)
      .def_property_readonly("viseme_names", &Motion::viseme_names)
      .def_property_readonly("visemes",
                             [](const Motion& x) {
                               return Array(x.visemes(), {x.frames(), static_cast<py::ssize_t>(x.viseme_names().size())});
                             },
                             "T x 15 OVRLipSync viseme weights, rows summing to 1.")
      .def_property_readonly("action_unit_names", &Motion::action_unit_names)
      .def_property_readonly("action_units",
                             [](const Motion& x) {
                               return Array(x.action_units(),
                                            {x.frames(), static_cast<py::ssize_t>(x.action_unit_names().size())});
                             })
      .def_property_readonly("mouth_opening", [](const Motion& x) { return Array(x.mouth_opening(), {x.frames()}); })
      .def_property_readonly("voicing", [](const Motion& x) { return Array(x.voicing(), {x.frames()}); })
      .def_property_readonly("mouth_shapes", &Motion::mouth_shapes, "One Rhubarb letter (A-H, X) per frame.")
      .def_property_readonly("mouth_cues",
                             [](const Motion& x) {
                               py::list out;
                               for (const Motion::MouthCue& c : x.mouth_cues())
                                 out.append(py::make_tuple(c.start, c.end, std::string(1, c.shape)));
                               return out;
                             },
                             "[(start, end, shape)]: Rhubarb's timed cues.")
      .def_property_readonly("samples", &Motion::samples)
      .def_property_readonly("sample_rate", &Motion::sample_rate)
      .def("to_json", &ToJson, "The bytes `voxface animate -o x.json` writes.")
      .def(
          "save",
          [](const Motion& x, const py::object& path, const std::string& format, const Model* model,
             const std::string& audio) {
            const std::string p = py::str(py::module_::import("os").attr("fspath")(path));
            Guarded([&] { Export(x, p, ExportContext{model, audio}, format); });
          },
          py::arg("path"), py::arg("format") = "", py::kw_only(), py::arg("model") = nullptr, py::arg("audio") = "",
          "Writes with the exporter for `format`, or else for the path's extension (.json, .csv,\n"
          ".controls.json, .tsv, .html, .glb, ... docs/api.md; the player, the head and .mp4 with the\n"
          "model, .html and .mp4 with the audio path; .mp4 once voxface.track was used).")
      .def("__repr__", [](const Motion& x) {
        return "<voxface.Motion " + std::to_string(x.frames()) + " frames at " +
               std::to_string(x.fps().num) + "/" + std::to_string(x.fps().den) + " fps, " +
               std::to_string(x.point_count()) + " points>";
      });
  m.def("exporter_names", [] { return ExporterNames(); }, "The formats save() knows (mp4 is written once voxface.track was used).");
}

}  // namespace voxface::python
