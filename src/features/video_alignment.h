// Delivering 100 Hz analysis frames at a video frame rate (docs/features.md "Video frames").
//
// Video frame t is centred on t / fps (src/core/glossary.h) and stands for the interval
// [(t - 1/2)/fps, (t + 1/2)/fps). Analysis frame k stands for the hop-long cell centred on its
// window centre c_k = (k hop + window/2)/rate, [c_k - hop/2, c_k + hop/2). A video frame's
// value is the average of the analysis frames weighted by how much of its interval each cell
// covers (area-weighted resampling of the piecewise-constant analysis track). Unlike point
// sampling or linear interpolation at t/fps this low-passes before decimating 100 Hz to 25 Hz,
// so a 20 ms burst is never missed or aliased, while staying centred exactly on t/fps.
// f0_hz is averaged over voiced cells only and is 0 when voiced cells cover under half of the
// frame's data, so the voiced/unvoiced boundary never produces a halved pitch.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "features/frame_analysis.h"
#include "core/rational.h"

namespace vox::features {

// Number of video frames a user expects for `num_samples` at `sample_rate`: every frame whose
// centre t/fps lies inside the audio, ceil(duration * fps), in exact integers. A GRID clip's
// audio track is 2.978 s (74.45 frames) against 3.000 s of video: both give the video's 75.
std::int64_t NumVideoFrames(std::int64_t num_samples, int sample_rate, Rational fps);

class VideoFrameAligner {
 public:
  // Receives one finished video frame: index t, time t/fps and dim values.
  using Emit = std::function<void(std::int64_t, double, const double*)>;

  // gated_column: column averaged over voiced cells only (f0_hz), or -1. max_frames: a frame
  // count fixed in advance (the video's own), or -1 to decide at Finish().
  VideoFrameAligner(const FrameLayout& layout, Rational fps, int dim, int gated_column,
                    std::int64_t max_frames);
  // Adds analysis frame number frames_pushed() (consecutive from 0).
  void Push(const double* row, const Emit& emit);
  // Emits every remaining frame below num_frames (frames past the last cell repeat the last
  // analysis frame, as the edges of deltas.m do). Requires at least one Push.
  void Finish(std::int64_t num_frames, const Emit& emit);
  std::int64_t frames_pushed() const { return pushed_; }

 private:
  struct Slot {
    std::vector<double> sum, gated_sum;
    double weight = 0.0, gated_weight = 0.0;
  };
  double Lo(std::int64_t t) const { return (static_cast<double>(t) - 0.5) / fps_.value(); }
  double Hi(std::int64_t t) const { return (static_cast<double>(t) + 0.5) / fps_.value(); }
  Slot& SlotFor(std::int64_t t) { return slots_[static_cast<std::size_t>(t % slots_.size())]; }
  void EmitFrame(std::int64_t t, const Emit& emit);

  FrameLayout layout_;
  Rational fps_;
  int dim_, gated_;
  std::int64_t max_frames_, pushed_ = 0, next_ = 0;
  std::vector<Slot> slots_;
  std::vector<double> last_row_, out_;
};

}  // namespace vox::features
