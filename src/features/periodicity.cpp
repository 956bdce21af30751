#include "features/periodicity.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace vox::features {

FramePeriodicity::FramePeriodicity(int sample_rate, Rational fps, const PitchOptions& options)
    : sample_rate_(sample_rate), fps_(fps), pitch_(options, sample_rate), scratch_(pitch_.MakeScratch()),
      window_(static_cast<std::size_t>(pitch_.window())) {}

PitchOptions FramePeriodicity::LevelBlind() {
  PitchOptions o;
  o.silence_dbfs = -300.0;  // the level of an all-zero window (pitch.cpp's 1e-30 floor)
  return o;
}

std::int64_t FramePeriodicity::WindowStart(std::int64_t t) const {
  // Centre t * den / num s, in samples, rounded down; the window is centred on it.
  const std::int64_t centre = t * fps_.den * sample_rate_ / fps_.num;
  return centre - pitch_.window() / 2;
}

void FramePeriodicity::Compute(std::int64_t t) {
  const std::int64_t start = WindowStart(t);
  for (int i = 0; i < pitch_.window(); ++i) {
    const std::int64_t at = start + i;
    window_[static_cast<std::size_t>(i)] =
        at >= buffer_start_ && at < received_ ? buffer_[static_cast<std::size_t>(at - buffer_start_)] : 0.0f;
  }
  double f0 = 0, voicing = 0;
  pitch_.Compute(window_.data(), &f0, &voicing, &scratch_);
  values_.push_back(voicing);
}

void FramePeriodicity::Push(const float* samples, std::size_t count) {
  buffer_.insert(buffer_.end(), samples, samples + count);
  received_ += static_cast<std::int64_t>(count);
  std::int64_t next = computed();
  while (WindowStart(next) + pitch_.window() <= received_) Compute(next++);
  // Keep only what the next frame's window still needs.
  const std::int64_t keep_from = std::clamp(WindowStart(next), buffer_start_, received_);
  buffer_.erase(buffer_.begin(), buffer_.begin() + (keep_from - buffer_start_));
  buffer_start_ = keep_from;
}

double FramePeriodicity::Take(std::int64_t t) {
  VOX_ASSERT(t >= values_first_);
  while (computed() <= t) Compute(computed());
  values_.erase(values_.begin(), values_.begin() + (t - values_first_));
  values_first_ = t;
  return values_.front();
}

double FramePeriodicity::Peek(std::int64_t t) const {
  if (t < values_first_ || t >= computed()) return std::numeric_limits<double>::quiet_NaN();
  return values_[static_cast<std::size_t>(t - values_first_)];
}

Eigen::VectorXd FramePeriodicity::Finish(Eigen::Index frames) {
  VOX_ASSERT(values_first_ == 0);
  while (static_cast<Eigen::Index>(values_.size()) < frames) Compute(static_cast<std::int64_t>(values_.size()));
  Eigen::VectorXd out(frames);
  for (Eigen::Index t = 0; t < frames; ++t) out(t) = values_[static_cast<std::size_t>(t)];
  return out;
}

}  // namespace vox::features
