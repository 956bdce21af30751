// voxface.Model.stream: a generator of frames over an iterable of numpy chunks (issue 24 point
// 2), each frame yielded as soon as the chunks so far make it final. The library's Stream runs
// with the GIL released; its callback only copies each frame into C++ storage, turned into
// Python objects after the call, so no Python object is touched from the library.
#include <deque>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "bindings.h"

namespace voxface::python {
namespace {

// One frame, copied out of the callback's pointers.
struct FrameCopy {
  int index = 0, state = 0;
  double time = 0, confidence = 0, opening = 0, voicing = 0, audio_seconds = 0;
  std::vector<double> points, blendshapes, visemes;
  char shape = 'X';
};

py::object ToPython(const FrameCopy& f) {
  py::dict d;
  d["index"] = f.index;
  d["time"] = f.time;
  d["state"] = f.state;
  d["confidence"] = f.confidence;
  py::array_t<double> points({static_cast<py::ssize_t>(f.points.size() / 2), py::ssize_t{2}});
  std::copy(f.points.begin(), f.points.end(), points.mutable_data());
  d["points"] = points;
  d["blendshapes"] = py::array_t<double>(static_cast<py::ssize_t>(f.blendshapes.size()), f.blendshapes.data());
  d["visemes"] = py::array_t<double>(static_cast<py::ssize_t>(f.visemes.size()), f.visemes.data());
  d["mouth_shape"] = std::string(1, f.shape);
  d["opening"] = f.opening;
  d["voicing"] = f.voicing;
  d["audio_seconds"] = f.audio_seconds;
  return py::module_::import("types").attr("SimpleNamespace")(**d);
}

// The iterator Model.stream returns: pulls a chunk from `chunks` only when no frame is waiting.
class FrameIterator {
 public:
  FrameIterator(const Model& model, py::iterator chunks, int rate, const AnimateOptions& options,
                const StreamOptions& stream_options)
      : chunks_(std::move(chunks)), animator_(Guarded([&] { return Animator(model, options); })), options_(stream_options),
        rate_(rate) {
    Start(1);  // checks the rate and options at once; restarted if the first chunk has more channels
  }
  FrameIterator(const FrameIterator&) = delete;  // the stream's callback holds `this`
  FrameIterator& operator=(const FrameIterator&) = delete;

  py::object Next() {
    while (ready_.empty() && !done_) {
      if (chunks_ != py::iterator::sentinel()) {
        const Samples s = ToSamples(py::reinterpret_borrow<py::object>(*chunks_), options_.name);
        ++chunks_;
        if (!pushed_ && s.channels != channels_) Start(s.channels);
        if (s.channels != channels_)
          throw py::value_error(options_.name + ": a chunk of " + std::to_string(s.channels) +
                                " channels after chunks of " + std::to_string(channels_));
        pushed_ = true;
        Guarded([&] { stream_->Push(s.data, s.count); });
      } else {
        done_ = true;
        Guarded([&] { stream_->Finish(); });
      }
    }
    if (ready_.empty()) throw py::stop_iteration();
    py::object frame = ToPython(ready_.front());
    ready_.pop_front();
    return frame;
  }
  double lookahead() const { return stream_->lookahead_seconds(); }

 private:
  void Start(int channels) {
    channels_ = channels;
    stream_.emplace(Guarded([&] { return animator_.Start(rate_, channels, [this](const Frame& f) { Take(f); }, options_); }));
  }

  void Take(const Frame& f) {
    FrameCopy c;
    c.index = f.index;
    c.state = f.state;
    c.time = f.time;
    c.confidence = f.confidence;
    c.points.assign(f.points, f.points + 2 * f.point_count);
    c.blendshapes.assign(f.blendshapes, f.blendshapes + f.blendshape_count);
    c.visemes.assign(f.visemes, f.visemes + f.viseme_count);
    c.opening = f.mouth_opening;
    c.voicing = f.voicing;
    c.shape = f.mouth_shape;
    c.audio_seconds = f.audio_seconds;
    ready_.push_back(std::move(c));
  }

  py::iterator chunks_;
  Animator animator_;
  StreamOptions options_;
  std::optional<Stream> stream_;
  int rate_ = 0, channels_ = 0;
  std::deque<FrameCopy> ready_;
  bool pushed_ = false, done_ = false;
};

}  // namespace

void BindStream(py::module_& m) {
  py::class_<FrameIterator>(m, "FrameStream", "Frames of Model.stream, as they become final.")
      .def("__iter__", [](FrameIterator& it) -> FrameIterator& { return it; })
      .def("__next__", &FrameIterator::Next)
      .def_property_readonly("lookahead_seconds", &FrameIterator::lookahead,
                             "Seconds of audio past a frame's time needed before it is yielded.");
  m.attr("Model").cast<py::class_<Model>>().def(
      "stream",
      [](const Model& model, const py::iterable& chunks, const py::object& rate, int lag, int block, bool soft,
         double gain, double warp, const std::string& name) {
        AnimateOptions o;
        o.soft = soft;
        o.gain = gain;
        o.warp = warp;
        StreamOptions so;
        so.lag = lag;
        so.block = block;
        so.keep_motion = false;
        so.name = name;
        return std::make_unique<FrameIterator>(model, py::iter(chunks), ToRate(rate, name), o, so);
      },
      py::arg("chunks"), py::arg("rate"), py::kw_only(), py::arg("lag") = 1, py::arg("block") = 1,
      py::arg("soft") = true, py::arg("gain") = 1.0, py::arg("warp") = 1.0, py::arg("name") = "<stream>",
      py::keep_alive<0, 2>(),
      "Frames for audio arriving in pieces: `chunks` an iterable of numpy arrays (1-D mono or frames x "
      "channels) at `rate` Hz. Yields each frame (index, time, state, confidence, points P x 2, blendshapes "
      "52, visemes 15, mouth_shape, opening, voicing, audio_seconds) as soon as it is final: `lag` frames of "
      "look-ahead past the features' own (docs/live.md). The features are normalised by the audio so far and "
      "the phonetic stream is left out, as a live stream must.");
}

}  // namespace voxface::python
