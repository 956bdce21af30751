// The C API's streams (voxface.h vf_stream_*) over voxface::Stream: the frame callback's return
// value stops a stream, as vf_progress_callback stops an animation.
#include <cstddef>
#include <memory>
#include <optional>

#include "api/c_api_impl.h"

struct vf_stream {
  std::optional<voxface::Stream> stream;
  vf_frame_callback on_frame = nullptr;
  void* user = nullptr;
  bool stopped = false;
};

namespace {

using voxface::capi::Call;
using voxface::capi::Fail;
using voxface::capi::Require;

// Thrown through the stream when the callback asked to stop.
struct Stopped {};

vf_stream_options Defaults() {
  const voxface::StreamOptions o;
  vf_stream_options c{};
  c.size = sizeof c;
  c.lag = o.lag;
  c.block = o.block;
  return c;
}

// Push or finish, with the callback's stop as VF_ERROR.
template <typename Body>
vf_status Run(vf_stream* s, const char* function, Body&& body) {
  if (s == nullptr) return Fail(VF_INVALID_ARGUMENT, std::string(function) + ": stream is NULL");
  if (s->stopped) return Fail(VF_ERROR, std::string(function) + ": the stream was stopped by the frame callback");
  bool stop = false;
  const vf_status status = Call([&] {
    try {
      body();
    } catch (const Stopped&) {
      stop = true;
    }
  });
  if (!stop) return status;
  s->stopped = true;
  return Fail(VF_ERROR, std::string(function) + ": stopped by the frame callback");
}

}  // namespace

extern "C" {

void vf_stream_options_init(vf_stream_options* options) {
  if (options != nullptr) *options = Defaults();
}

vf_status vf_stream_start(const vf_animator* animator, int sample_rate, int channels, const vf_stream_options* options,
                          vf_frame_callback on_frame, void* user_data, vf_stream** out) {
  if (out != nullptr) *out = nullptr;
  return Call([&] {
    Require(animator, "vf_stream_start", "animator");
    Require(out, "vf_stream_start", "out");
    vf_stream_options c = Defaults();
    if (options != nullptr) {
      if (options->size < offsetof(vf_stream_options, block) + sizeof(int))
        throw voxface::capi::InvalidArgument{"vf_stream_start: options.size is not set (vf_stream_options_init)"};
      c.lag = options->lag;
      c.block = options->block;
    }
    if (c.lag < 0 || c.lag > 100000 || c.block < 1 || c.block > 100000)
      throw voxface::capi::InvalidArgument{"vf_stream_start: lag must be 0-100000 and block 1-100000"};
    auto s = std::make_unique<vf_stream>();
    s->on_frame = on_frame;
    s->user = user_data;
    vf_stream* raw = s.get();
    voxface::StreamOptions o;
    o.lag = c.lag;
    o.block = c.block;
    o.keep_motion = false;  // frames reach C through the callback only
    s->stream = animator->animator.Start(sample_rate, channels, [raw](const voxface::Frame& f) {
      if (!raw->on_frame) return;
      const vf_frame frame{f.index, f.time, f.state, f.confidence, f.points, f.point_count, f.blendshapes,
                           f.blendshape_count, f.visemes, f.viseme_count, f.mouth_opening, f.voicing, f.mouth_shape,
                           f.audio_seconds};
      if (raw->on_frame(&frame, raw->user) != 0) throw Stopped{};
    }, o);
    *out = s.release();
  });
}

vf_status vf_stream_push(vf_stream* stream, const float* samples, size_t count) {
  return Run(stream, "vf_stream_push", [&] {
    if (count > 0) Require(samples, "vf_stream_push", "samples");
    stream->stream->Push(samples, count);
  });
}

vf_status vf_stream_finish(vf_stream* stream) {
  return Run(stream, "vf_stream_finish", [&] { stream->stream->Finish(); });
}

double vf_stream_lookahead_seconds(const vf_stream* stream) {
  return stream == nullptr ? -1.0 : stream->stream->lookahead_seconds();
}

void vf_stream_free(vf_stream* stream) { delete stream; }

}  // extern "C"
