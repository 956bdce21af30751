// voxface.Model: load, properties, and animate (the Animator is made per call: it is a few
// matrices, far cheaper than the audio it animates, and keeps Model the only object to hold).
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "bindings.h"

namespace voxface::python {
namespace {

AnimateOptions Options(bool soft, double gain, double velocity_weight, double warp, bool adapt, bool phonetic,
                       const std::string& transcript) {
  AnimateOptions o;
  o.transcript = transcript;
  o.phonetic = phonetic;
  o.soft = soft;
  o.gain = gain;
  o.velocity_weight = velocity_weight;
  o.warp = warp;
  o.adapt = adapt;
  return o;
}

// animate(path) or animate(samples, rate): one Python method, two library calls.
Motion Animate(const Model& model, const py::object& audio, const py::object& rate, bool soft, double gain,
               double velocity_weight, double warp, bool adapt, bool phonetic, const std::string& transcript,
               const std::string& name, const py::object& progress) {
  const AnimateOptions options = Options(soft, gain, velocity_weight, warp, adapt, phonetic, transcript);
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("animate: `progress` must be callable as progress(stage, unit, done, total)");
  if (py::isinstance<py::str>(audio) || py::hasattr(audio, "__fspath__")) {
    if (!rate.is_none())
      throw py::type_error("animate: `rate` is for a numpy array of samples; a file carries its own");
    const std::string path = py::str(py::module_::import("os").attr("fspath")(audio));
    if (progress.is_none()) return Guarded([&] { return Animator(model, options).AnimateFile(path); });
    // Called from the library's threads with the GIL released: each report takes it. The
    // callable is held by reference, alive for the whole call. What it raises ends the call (the
    // library wraps it as its own Error on the way out) and is raised again here, as it was.
    std::exception_ptr raised;
    const ProgressCallback report = [&progress, &raised](const Progress& p) {
      py::gil_scoped_acquire gil;
      try {
        progress(p.stage, p.unit, p.done, p.total);
      } catch (py::error_already_set&) {
        raised = std::current_exception();
        throw;
      }
    };
    try {
      return Guarded([&] { return Animator(model, options).AnimateFile(path, report); });
    } catch (...) {
      if (raised) std::rethrow_exception(raised);
      throw;
    }
  }
  if (!progress.is_none())
    throw py::type_error("animate: `progress` reports on a file; an array of samples is animated at once");
  const std::string what = name.empty() ? "<samples>" : name;
  if (rate.is_none())
    throw py::type_error(what + ": animate(samples, rate): the sample rate (Hz) is required with an array");
  const int r = ToRate(rate, what);
  const Samples s = ToSamples(audio, what);  // under the GIL: it reads the numpy array
  return Guarded([&] { return Animator(model, options).Animate(s.data, s.count, r, s.channels, what); });
}

}  // namespace

void BindModel(py::module_& m) {
  py::class_<Model>(m, "Model", "A trained voxface model (`voxface train` writes one); cheap to copy.")
      .def_static(
          "load",
          [](const std::optional<std::string>& path) {
            return Guarded([&] { return path ? Model::Load(*path) : Model::Default(); });
          },
          py::arg("path") = py::none(), "Reads a .vxf file; without a path, the embedded default model.")
      .def_static("default", [] { return Guarded([] { return Model::Default(); }); },
                  "The default model embedded in the library (GRID speaker 1).")
      .def_static(
          "from_bytes",
          [](const py::bytes& data, const std::string& name) {
            std::string bytes = data;  // copied under the GIL; the model keeps its own copy anyway
            return Guarded([&] { return Model::FromBytes(bytes.data(), bytes.size(), name); });
          },
          py::arg("data"), py::arg("name") = "<memory>", "A model from the bytes of a .vxf file.")
      .def_property_readonly("name", &Model::name)
      .def_property_readonly("fps", [](const Model& x) { return x.fps().value(); })
      .def_property_readonly("fps_ratio", [](const Model& x) { return py::make_tuple(x.fps().num, x.fps().den); })
      .def_property_readonly("point_names", &Model::point_names)
      .def_property_readonly("components", &Model::components)
      .def_property_readonly("states", &Model::states)
      .def_property_readonly("provenance",
                             [](const Model& x) { return py::module_::import("json").attr("loads")(x.provenance_json()); })
      .def_property_readonly("provenance_json", &Model::provenance_json)
      .def(
          "adapted",
          [](const Model& x, const std::vector<std::string>& paths) {
            return Guarded([&] { return x.AdaptedTo(paths); });
          },
          py::arg("paths"),
          "The model adapted to one voice from recordings of it (voxface adapt): a VTLN warp from the "
          "voice's pitch against the model's speaker's and an fMLLR transform of its features, which its "
          "animations apply.")
      .def_property_readonly("warp", [](const Model& x) { return Guarded([&] { return x.warp(); }); })
      .def("animate", &Animate, py::arg("audio"), py::arg("rate") = py::none(), py::kw_only(),
           py::arg("soft") = true, py::arg("gain") = 1.0, py::arg("velocity_weight") = 1.0, py::arg("warp") = 1.0,
           py::arg("adapt") = false, py::arg("phonetic") = true, py::arg("transcript") = "", py::arg("name") = "",
           py::arg("progress") = py::none(),
           "Facial motion for speech: a file path, or a numpy array of samples with its rate (Hz). warp scales "
           "the voice's frequencies before analysis (VTLN, 0.8-1.25); adapt=True chooses it from the voice's "
           "pitch against the model's speaker's, then fits an fMLLR transform of the features. phonetic=False leaves out a model's phonetic stream (pocketsphinx's "
           "phone posteriors; ~20x faster, other voices followed less well). transcript: what the speech says, "
           "aligned into the phonetic stream. progress(stage, unit, done, total), for a file: told how far each "
           "stage has got (total 0: unknown); what it raises stops the call and is raised here.")
      .def("__repr__", [](const Model& x) {
        return "<voxface.Model " + x.name() + ": " + std::to_string(x.point_names().size()) + " points, " +
               std::to_string(x.states()) + " states>";
      });
}

}  // namespace voxface::python
