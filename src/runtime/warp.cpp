#include "runtime/warp.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"

namespace vox::runtime {

Warp Warp::Of(double alpha, int rate) {
  if (!(alpha >= 0.8 && alpha <= 1.25)) Fail("warp {} is outside 0.8..1.25", alpha);
  Warp w;
  w.rate = rate;
  w.resampled_rate = static_cast<int>(std::lround(rate / alpha));
  return w;
}

Rational Warp::Fps(Rational fps) const {
  // fps * rate / resampled_rate, reduced.
  std::int64_t num = fps.num * rate, den = fps.den * resampled_rate;
  const std::int64_t g = std::gcd(num, den);
  return Rational{num / g, den / g};
}

double PitchWarp(double f0_hz, double reference_hz) {
  if (!(f0_hz > 0 && reference_hz > 0)) return 1.0;
  const double alpha = std::cbrt(reference_hz / f0_hz);
  return std::clamp(std::round(alpha / 0.04) * 0.04, 0.84, 1.16);
}

WarpedSource::WarpedSource(audio::AudioSource& inner, Warp warp)
    : inner_(&inner), warp_(warp), resampler_(warp.rate, warp.resampled_rate) {
  if (inner_->sample_rate() != warp_.rate)
    Fail("{}: audio at {} Hz, the warp is for {} Hz", inner_->name(), inner_->sample_rate(), warp_.rate);
  in_.resize(8192);
}

std::size_t WarpedSource::Read(float* out, std::size_t max_samples) {
  while (ready_pos_ == ready_.size() && !ended_) {
    ready_.clear();
    ready_pos_ = 0;
    const std::size_t n = inner_->Read(in_.data(), in_.size());
    consumed_ += static_cast<std::int64_t>(n);
    if (n == 0) {
      resampler_.Flush(ready_);
      ended_ = true;
    } else {
      resampler_.Process(in_.data(), n, ready_);
    }
  }
  const std::size_t n = std::min(max_samples, ready_.size() - ready_pos_);
  std::copy_n(ready_.begin() + static_cast<std::ptrdiff_t>(ready_pos_), n, out);
  ready_pos_ += n;
  return n;
}

std::size_t ReplaySource::Read(float* out, std::size_t max_samples) {
  if (pos_ < head_.size()) {
    const std::size_t n = std::min(max_samples, head_.size() - pos_);
    std::copy_n(head_.begin() + static_cast<std::ptrdiff_t>(pos_), n, out);
    pos_ += n;
    return n;
  }
  return rest_.Read(out, max_samples);
}

}  // namespace vox::runtime
