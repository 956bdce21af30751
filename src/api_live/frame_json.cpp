// The JSON lines of a live stream (include/voxface/live.hpp): written with fmt, not a JSON
// library, because a frame's ~220 numbers go out 25 times a second per client.
#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "voxface/live.hpp"

namespace voxface::live {
namespace {

// Shortest of %.5g: finite by construction (the runtime checks every frame).
void Number(fmt::memory_buffer& out, double v) {
  if (!std::isfinite(v)) v = 0;  // never NaN in the output
  fmt::format_to(std::back_inserter(out), "{:.5g}", v);
}

void Array(fmt::memory_buffer& out, const double* v, int n) {
  out.push_back('[');
  for (int i = 0; i < n; ++i) {
    if (i) out.push_back(',');
    Number(out, v[i]);
  }
  out.push_back(']');
}

}  // namespace

double Clock::Seconds() {
  static const auto start = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

StreamInfo Describe(const Animator& animator, const Stream& stream) {
  StreamInfo info;
  info.fps = animator.model().fps();
  info.lookahead_seconds = stream.lookahead_seconds();
  info.point_names = animator.model().point_names();
  const Motion names;
  info.blendshape_names = names.blendshape_names();
  info.viseme_names = names.viseme_names();
  return info;
}

std::string HeaderJson(const StreamInfo& info) {
  nlohmann::ordered_json j;  // "voxface_live" first: what a reader checks before the rest
  j["voxface_live"] = 1;
  j["fps"] = static_cast<double>(info.fps.num) / info.fps.den;
  j["lookahead_ms"] = std::round(info.lookahead_seconds * 1e4) / 10;
  j["points"] = info.point_names;
  j["blendshapes"] = info.blendshape_names;
  j["visemes"] = info.viseme_names;
  return j.dump();
}

std::string FrameJson(const Frame& f, double emitted_at) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "{{\"frame\":{},\"time\":", f.index);
  Number(out, f.time);
  fmt::format_to(std::back_inserter(out), ",\"emitted_at\":{:.6f},\"state\":{},\"confidence\":", emitted_at, f.state);
  Number(out, f.confidence);
  fmt::format_to(std::back_inserter(out), ",\"points\":[");
  for (int p = 0; p < f.point_count; ++p) {
    if (p) out.push_back(',');
    Array(out, f.points + 2 * p, 2);
  }
  fmt::format_to(std::back_inserter(out), "],\"blendshapes\":");
  Array(out, f.blendshapes, f.blendshape_count);
  fmt::format_to(std::back_inserter(out), ",\"visemes\":");
  Array(out, f.visemes, f.viseme_count);
  fmt::format_to(std::back_inserter(out), ",\"mouth_shape\":\"{}\",\"opening\":", f.mouth_shape);
  Number(out, f.mouth_opening);
  fmt::format_to(std::back_inserter(out), ",\"voicing\":");
  Number(out, f.voicing);
  out.push_back('}');
  return fmt::to_string(out);
}

PcmFormat::Encoding ParseEncoding(const std::string& name) {
  if (name == "s16le") return PcmFormat::Encoding::kS16le;
  if (name == "f32le") return PcmFormat::Encoding::kF32le;
  throw UsageError("--format: '" + name + "' is not a raw PCM encoding voxface reads (s16le, f32le)");
}

AudioInput::~AudioInput() = default;

}  // namespace voxface::live
