// voxface::Stream over runtime::AnimationStream (runtime/stream.h) and the per-frame controls
// (controls/frame_controls.h): the input downmixed and resampled to the analysis rate as it
// arrives, each final frame handed to the callback with its controls.
#include <cmath>
#include <exception>
#include <optional>

#include "api/internal.h"
#include "audio/downmix.h"
#include "audio/memory_source.h"
#include "audio/stream_resampler.h"
#include "controls/frame_controls.h"
#include "features/video_alignment.h"

namespace voxface {
namespace {

// The most the resampler holds back, in seconds, fed 10 ms at a time (what a capture callback
// gives): measured on a second of silence, past its start.
double ResamplerDelay(int from, int to) {
  if (from == to) return 0;
  vox::audio::StreamResampler r(from, to);
  const auto piece = static_cast<std::size_t>(std::max(1, from / 100));
  const std::vector<float> zeros(piece, 0.0f);
  std::vector<float> out;
  double in = 0, worst = 0;
  for (int i = 0; i < 100; ++i) {
    r.Process(zeros.data(), zeros.size(), out);
    in += static_cast<double>(piece);
    if (i >= 20) worst = std::max(worst, in / from - static_cast<double>(out.size()) / to);
  }
  return worst;
}

// Thrown through the runtime when the user's callback threw (rethrown as it was by Push).
struct CallbackThrew {};

}  // namespace

struct Stream::Impl {
  std::shared_ptr<const Animator::Impl> animator;
  int rate = 0, channels = 0;
  FrameCallback on_frame;
  StreamOptions options;
  std::optional<vox::audio::StreamResampler> resampler;  // audio/stream_resampler.h: ~1 ms held back
  std::unique_ptr<vox::runtime::AnimationStream> stream;
  std::optional<vox::controls::FrameControls> controls;
  std::vector<float> mono, resampled;
  double delay = 0;
  int64_t pushed = 0;  // input frames (samples per channel)
  // The motion so far, when kept.
  std::vector<int> states;
  std::vector<double> confidence, energy, periodicity;
  std::vector<Eigen::RowVectorXd> points, coefficients;
  std::exception_ptr callback_error;
  bool finished = false;

  void OnFrame(const vox::runtime::StreamFrame& f) {
    const vox::controls::FrameControlValues& c = controls->Next(f.points, f.energy, f.periodicity);
    if (options.keep_motion) {
      states.push_back(f.state);
      confidence.push_back(f.confidence);
      energy.push_back(f.energy.front());
      periodicity.push_back(f.periodicity.front());
      points.push_back(f.points);
      coefficients.push_back(f.coefficients);
    }
    if (!on_frame) return;
    Frame frame;
    frame.index = static_cast<int>(f.index);
    frame.time = f.time;
    frame.state = f.state;
    frame.confidence = f.confidence;
    frame.points = f.points.data();
    frame.point_count = static_cast<int>(f.points.size() / 2);
    frame.blendshapes = c.blendshapes.data();
    frame.blendshape_count = static_cast<int>(c.blendshapes.size());
    frame.visemes = c.visemes.data();
    frame.viseme_count = static_cast<int>(c.visemes.size());
    frame.mouth_opening = c.opening;
    frame.voicing = c.voiced;
    frame.mouth_shape = c.shape;
    frame.audio_seconds = static_cast<double>(pushed) / rate;
    try {
      on_frame(frame);
    } catch (...) {
      callback_error = std::current_exception();
      throw CallbackThrew{};
    }
  }

  // Runs body, the user's exception out as it was thrown, ours as voxface::Error.
  template <typename Body>
  void Run(Body&& body) {
    if (callback_error) throw Error(options.name + ": ended by an exception from its frame callback");
    try {
      detail::Guard(body);
    } catch (const CallbackThrew&) {
      finished = true;
      std::rethrow_exception(callback_error);
    }
  }

  void Feed(const float* samples, std::size_t count) {
    const auto frames = count / static_cast<std::size_t>(channels);
    mono.resize(frames);
    vox::audio::DownmixToMono(samples, frames, channels, mono.data());
    if (resampler) {
      resampled.clear();
      resampler->Process(mono.data(), mono.size(), resampled);
      stream->Push(resampled.data(), resampled.size());
    } else {
      stream->Push(mono.data(), mono.size());
    }
  }
};

Stream::Stream(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Stream::~Stream() = default;
Stream::Stream(Stream&&) noexcept = default;
Stream& Stream::operator=(Stream&&) noexcept = default;

Stream Animator::Start(int sample_rate, int channels, FrameCallback on_frame) const {
  return Start(sample_rate, channels, std::move(on_frame), StreamOptions{});
}

Stream Animator::Start(int sample_rate, int channels, FrameCallback on_frame, const StreamOptions& options) const {
  return detail::Guard([&] {
    // The same checks as Animate, at once, so a bad rate fails before any audio is pushed.
    const vox::runtime::Animator& live = impl_->Streaming();
    vox::audio::OpenSamples(nullptr, 0, sample_rate, channels, options.name, live.open_options());
    auto s = std::make_unique<Stream::Impl>();
    s->animator = impl_;
    s->rate = sample_rate;
    s->channels = channels;
    s->on_frame = std::move(on_frame);
    s->options = options;
    const int target = live.open_options().target_rate;
    if (sample_rate != target) s->resampler.emplace(sample_rate, target);
    s->delay = ResamplerDelay(sample_rate, target);
    Stream::Impl* raw = s.get();
    s->stream = std::make_unique<vox::runtime::AnimationStream>(
        live, vox::runtime::StreamOptions{options.lag, options.block, options.name},
        [raw](const vox::runtime::StreamFrame& f) { raw->OnFrame(f); });
    vox::controls::FrameControlOptions c;
    c.controls.voicing.silence_energy = live.silence_energy();
    s->controls.emplace(live.model(), c);
    return Stream(std::move(s));
  });
}

void Stream::Push(const float* samples, std::size_t count) {
  const std::string name = impl_ ? impl_->options.name : "<stream>";
  if (!impl_ || impl_->finished) throw Error(name + ": Push after Finish");
  if (count > 0 && samples == nullptr) throw Error(name + ": no sample buffer");
  if (count % static_cast<std::size_t>(impl_->channels) != 0)
    throw Error(name + ": " + std::to_string(count) + " samples is not a whole number of " +
                std::to_string(impl_->channels) + "-channel frames");
  impl_->pushed += static_cast<int64_t>(count / static_cast<std::size_t>(impl_->channels));
  impl_->Run([&] { impl_->Feed(samples, count); });
}

Motion Stream::Finish() {
  if (!impl_ || impl_->finished) throw Error((impl_ ? impl_->options.name : std::string("<stream>")) + ": Finish called twice");
  Impl& s = *impl_;
  s.Run([&] {
    s.finished = true;
    if (s.resampler) {
      s.resampled.clear();
      s.resampler->Flush(s.resampled);
      s.stream->Push(s.resampled.data(), s.resampled.size());
    }
    s.stream->Finish();
  });
  const vox::runtime::Animator& live = s.animator->Streaming();
  vox::runtime::Animation a;
  a.frame_rate = live.model().frame_rate;
  a.point_names = live.model().face_space.point_names();
  const auto t = static_cast<Eigen::Index>(s.states.size());
  a.states = std::move(s.states);
  a.confidence = Eigen::Map<const Eigen::VectorXd>(s.confidence.data(), t);
  const Eigen::Index p = t ? s.points.front().size() : 2 * static_cast<Eigen::Index>(a.point_names.size());
  const Eigen::Index k = t ? s.coefficients.front().size() : live.model().face_space.components();
  a.points.resize(t, p);
  a.coefficients.resize(t, k);
  for (Eigen::Index i = 0; i < t; ++i) {
    a.points.row(i) = s.points[static_cast<std::size_t>(i)];
    a.coefficients.row(i) = s.coefficients[static_cast<std::size_t>(i)];
  }
  if (t && !std::isnan(s.energy.front())) a.energy = Eigen::Map<const Eigen::VectorXd>(s.energy.data(), t);
  if (t && !std::isnan(s.periodicity.front()))
    a.periodicity = Eigen::Map<const Eigen::VectorXd>(s.periodicity.data(), t);
  a.silence_energy = live.silence_energy();
  a.samples = s.stream->samples();
  a.sample_rate = live.open_options().target_rate;
  s.points.clear();
  s.coefficients.clear();
  return detail::WrapMotion(std::move(a), s.animator->model);
}

double Stream::lookahead_seconds() const {
  if (!impl_) return 0;
  return impl_->stream->lookahead_seconds() + impl_->delay;
}

}  // namespace voxface
