// voxface::Animator and Stream over the runtime's Animator (runtime/animate.h).
#include <optional>
#include <utility>

#include "api/internal.h"
#include "audio/memory_source.h"

namespace voxface {
namespace {

vox::runtime::AnimateOptions Internal(const AnimateOptions& o) {
  vox::runtime::AnimateOptions r;
  r.soft = o.soft;
  r.trajectory.velocity_weight = o.velocity_weight;
  r.gain = o.gain;
  r.warp = o.warp;
  r.adapt = o.adapt;
  r.running_normalization = o.running_normalization;
  r.phonetic = o.phonetic;
  r.phonetic_weight = o.phonetic_weight;
  r.transcript = o.transcript;
  return r;
}

}  // namespace

struct Animator::Impl {
  Model model;
  AnimateOptions options;
  vox::runtime::Animator animator;

  Impl(const Model& m, const AnimateOptions& o) : model(m), options(o), animator(m.impl().model, Internal(o)) {}

  Motion Animate(const float* samples, std::size_t count, int rate, int channels, const std::string& name) const {
    return detail::Guard([&] {
      auto source = vox::audio::OpenSamples(samples, count, rate, channels, name, animator.open_options());
      return detail::WrapMotion(animator.Run(*source), model);
    });
  }
};

void CheckAnimateOptions(const AnimateOptions& options) {
  detail::Guard([&] { Internal(options).Validate(); });
}

Animator::Animator(const Model& model, const AnimateOptions& options)
    : impl_(detail::Guard([&] { return std::make_shared<const Impl>(model, options); })) {}
Animator::~Animator() = default;
Animator::Animator(Animator&&) noexcept = default;
Animator& Animator::operator=(Animator&&) noexcept = default;

const Model& Animator::model() const { return impl_->model; }
const AnimateOptions& Animator::options() const { return impl_->options; }

Motion Animator::AnimateFile(const std::string& path) const {
  return detail::Guard([&] {
    auto source = vox::audio::OpenAudio(path, impl_->animator.open_options());
    return detail::WrapMotion(impl_->animator.Run(*source), impl_->model);
  });
}

Motion Animator::AnimateFile(const std::string& path, const ProgressCallback& progress) const {
  return detail::Guard([&] {
    auto source = vox::audio::OpenAudio(path, impl_->animator.open_options());
    return detail::WrapMotion(impl_->animator.Run(*source, detail::Reporter(progress)), impl_->model);
  });
}

Motion Animator::Animate(const float* samples, std::size_t count, int sample_rate, int channels,
                         const std::string& name) const {
  return impl_->Animate(samples, count, sample_rate, channels, name);
}

// Batch-equivalent: the pushed samples are kept and animated as one buffer at Finish().
struct Stream::Impl {
  std::shared_ptr<const Animator::Impl> animator;
  int rate, channels;
  FrameCallback on_frame;
  std::vector<float> samples;
  bool finished = false;
};

Stream::Stream(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Stream::~Stream() = default;
Stream::Stream(Stream&&) noexcept = default;
Stream& Stream::operator=(Stream&&) noexcept = default;

Stream Animator::Start(int sample_rate, int channels, FrameCallback on_frame) const {
  return detail::Guard([&] {
    // The same checks as Animate, at once, so a bad rate fails before any audio is pushed.
    vox::audio::OpenSamples(nullptr, 0, sample_rate, channels, "<stream>", impl_->animator.open_options());
    return Stream(std::make_unique<Stream::Impl>(Stream::Impl{impl_, sample_rate, channels, std::move(on_frame), {}}));
  });
}

void Stream::Push(const float* samples, std::size_t count) {
  if (!impl_ || impl_->finished) throw Error("<stream>: Push after Finish");
  if (count > 0 && samples == nullptr) throw Error("<stream>: no sample buffer");
  impl_->samples.insert(impl_->samples.end(), samples, samples + count);
}

Motion Stream::Finish() {
  if (!impl_ || impl_->finished) throw Error("<stream>: Finish called twice");
  impl_->finished = true;
  Motion motion =
      impl_->animator->Animate(impl_->samples.data(), impl_->samples.size(), impl_->rate, impl_->channels, "<stream>");
  impl_->samples = {};
  if (impl_->on_frame) {
    const vox::runtime::Animation& a = motion.impl().animation;
    std::vector<double> row(static_cast<std::size_t>(a.points.cols()));
    for (int t = 0; t < a.frames(); ++t) {
      for (Eigen::Index c = 0; c < a.points.cols(); ++c) row[static_cast<std::size_t>(c)] = a.points(t, c);
      impl_->on_frame(Frame{t, a.time(t), a.states[static_cast<std::size_t>(t)], a.confidence(t), row.data(),
                            static_cast<int>(a.point_names.size())});
    }
  }
  return motion;
}

}  // namespace voxface
