// voxface::Animator over the runtime's Animator (runtime/animate.h); its streams: stream.cpp.
#include <optional>
#include <utility>

#include "api/internal.h"
#include "audio/memory_source.h"

namespace voxface {

using detail::Internal;

vox::runtime::AnimateOptions detail::Internal(const AnimateOptions& o) {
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

Animator::Impl::Impl(const Model& m, const AnimateOptions& o)
    : model(m), options(o), animator(m.impl().model, Internal(o)) {}

const vox::runtime::Animator& Animator::Impl::Streaming() const {
  std::call_once(streaming_once_, [&] { streaming_.emplace(vox::runtime::StreamingAnimator(model.impl().model, Internal(options))); });
  return *streaming_;
}

Motion Animator::Impl::Animate(const float* samples, std::size_t count, int rate, int channels,
                               const std::string& name) const {
  return detail::Guard([&] {
    auto source = vox::audio::OpenSamples(samples, count, rate, channels, name, animator.open_options());
    return detail::WrapMotion(animator.Run(*source), model);
  });
}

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

}  // namespace voxface
