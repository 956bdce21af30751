// How periodic the sound is at each video frame: the height of the normalised square difference
// function's pitch peak (MPM, pitch.h) over a window centred on the frame. Voiced speech reads
// 0.7-1; noise, a breath or a fricative stays under about 0.45. The controls use it to tell a
// breath (sound, but no voice anywhere near) from speech (issue 23 point 2): energy alone cannot,
// as a breath can be as loud as a quiet syllable.
//
//   features::FramePeriodicity p(16000, Rational{25, 1});
//   p.Push(samples, n);          // any block sizes: the same values
//   Eigen::VectorXd v = p.Finish(frames);
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/rational.h"
#include "features/pitch.h"

namespace vox::features {

class FramePeriodicity {
 public:
  // Video frame t is centred on t / fps (src/core/glossary.h); its window is PitchOptions'
  // 40 ms, which holds two periods of the lowest voice and is one frame long at 25 fps.
  FramePeriodicity(int sample_rate, Rational fps, const PitchOptions& options = LevelBlind());
  // The pitch track's options with no silence level: the NSDF does not depend on the level, and
  // a quiet recording's voice is as periodic as a loud one's (telling silence is the energy's
  // job), so only digital silence reads 0.
  static PitchOptions LevelBlind();
  // Appends mono samples; computes every frame whose window they complete.
  void Push(const float* samples, std::size_t count);
  // The first `frames` frames (computing the rest with zeros past the end, as the pitch track
  // pads), so that the values line up with the feature table's rows.
  Eigen::VectorXd Finish(Eigen::Index frames);
  // The streaming form, for a reader that takes each frame once, in order (runtime/stream.h):
  // frames computed so far, and frame t's value (t >= the last one taken; beyond computed()
  // only once the input has ended, then with zeros past the end as Finish), forgetting the
  // frames before it so memory stays flat. Finish() is not called on a stream read this way.
  std::int64_t computed() const { return values_first_ + static_cast<std::int64_t>(values_.size()); }
  double Take(std::int64_t t);
  // Frame t's value if computed (t >= the last one taken), else NaN; forgets nothing.
  double Peek(std::int64_t t) const;

 private:
  // The first sample of frame t's window (may be negative near the start).
  std::int64_t WindowStart(std::int64_t t) const;
  void Compute(std::int64_t t);

  int sample_rate_;
  Rational fps_;
  PitchComputer pitch_;
  PitchComputer::Scratch scratch_;
  std::vector<float> buffer_;  // samples from buffer_start_ on
  std::vector<float> window_;  // one frame's window, zero-padded outside the input
  std::int64_t buffer_start_ = 0, received_ = 0;
  std::vector<double> values_;  // frames [values_first_, computed()) computed so far
  std::int64_t values_first_ = 0;
};

}  // namespace vox::features
