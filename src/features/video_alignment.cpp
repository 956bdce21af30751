#include "features/video_alignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "core/error.h"

namespace vox::features {

std::int64_t NumVideoFrames(std::int64_t num_samples, int sample_rate, Rational fps) {
  // Frames t >= 0 whose centre t/fps lies inside the audio, t/fps < n/rate:
  // ceil(n * num / (rate * den)) in integers.
  VOX_ASSERT(num_samples >= 0 && fps.num > 0 &&
             num_samples < std::numeric_limits<std::int64_t>::max() / (2 * fps.num));
  const std::int64_t denom = std::int64_t{sample_rate} * fps.den;
  return (num_samples * fps.num + denom - 1) / denom;
}

VideoFrameAligner::VideoFrameAligner(const FrameLayout& layout, Rational fps, int dim,
                                     int gated_column, std::int64_t max_frames)
    : layout_(layout), fps_(fps), dim_(dim), gated_(gated_column), max_frames_(max_frames) {
  // Pending frames overlap one cell at most: hop * fps + 2 of them, plus one spare.
  const auto pending = static_cast<std::size_t>(
      std::ceil(static_cast<double>(layout.hop) / layout.sample_rate * fps.value())) + 3;
  slots_.resize(pending);
  for (Slot& s : slots_) {
    s.sum.assign(dim_, 0.0);
    s.gated_sum.assign(dim_, 0.0);
  }
  last_row_.assign(dim_, 0.0);
  out_.assign(dim_, 0.0);
}

void VideoFrameAligner::EmitFrame(std::int64_t t, const Emit& emit) {
  Slot& s = SlotFor(t);
  if (s.weight > 0.0) {
    for (int j = 0; j < dim_; ++j) out_[j] = s.sum[j] / s.weight;
    if (gated_ >= 0)
      out_[gated_] = s.gated_weight >= 0.5 * s.weight ? s.gated_sum[gated_] / s.gated_weight : 0.0;
  } else {
    out_ = last_row_;  // no cell overlaps (fps above 100 or past the end): nearest frame
  }
  emit(t, static_cast<double>(t) * fps_.den / fps_.num, out_.data());
  std::fill(s.sum.begin(), s.sum.end(), 0.0);
  std::fill(s.gated_sum.begin(), s.gated_sum.end(), 0.0);
  s.weight = s.gated_weight = 0.0;
}

void VideoFrameAligner::Push(const double* row, const Emit& emit) {
  const double centre = layout_.CentreTime(pushed_);
  const double half = 0.5 * layout_.hop / layout_.sample_rate;
  const double lo = centre - half, hi = centre + half;
  std::copy(row, row + dim_, last_row_.begin());
  for (std::int64_t t = next_; Lo(t) < hi && (max_frames_ < 0 || t < max_frames_); ++t) {
    const double w = std::min(hi, Hi(t)) - std::max(lo, Lo(t));
    if (w <= 0.0) continue;
    VOX_ASSERT(t - next_ < static_cast<std::int64_t>(slots_.size()));
    Slot& s = SlotFor(t);
    for (int j = 0; j < dim_; ++j) s.sum[j] += w * row[j];
    s.weight += w;
    if (gated_ >= 0 && row[gated_] > 0.0) {
      s.gated_sum[gated_] += w * row[gated_];
      s.gated_weight += w;
    }
  }
  ++pushed_;
  // Frames whose interval ends inside this cell have all their data.
  while (Hi(next_) <= hi && (max_frames_ < 0 || next_ < max_frames_)) EmitFrame(next_++, emit);
}

void VideoFrameAligner::Finish(std::int64_t num_frames, const Emit& emit) {
  VOX_ASSERT(pushed_ > 0);
  if (max_frames_ >= 0) num_frames = max_frames_;
  while (next_ < num_frames) EmitFrame(next_++, emit);
}

}  // namespace vox::features
