// Animation of a voice as it arrives (issue 24 point 1): samples pushed in any pieces, each video
// frame delivered as soon as it is final, memory flat however long the stream runs.
//   features, frame by frame (features/feature_pipeline.h) with the running normalisation
//   (running_normalizer.h) in place of the utterance's -> the vocal HMM's emissions ->
//   the runtime's back half (motion_decoder.h: fixed-lag forward-backward and Viterbi, eq. 3
//   over a sliding window) -> the frame's points.
// Frame t leaves once the features of frame t + lag have arrived: its look-ahead is the
// features' own (their analysis window and deltas, measured: FeatureLookahead) plus `lag`
// frames. A lag of at least the input's length delivers everything at Finish(): offline
// `animate` with the running normalisation and without the phonetic stream, up to rounding.
//
//   const runtime::Animator animator = runtime::StreamingAnimator(model, {});
//   runtime::AnimationStream stream(animator, {.lag = 1}, [](const StreamFrame& f) { ... });
//   stream.Push(samples, n);   // mono, at animator.open_options().target_rate; any n
//   stream.Finish();
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "audio/resampler.h"
#include "features/feature_pipeline.h"
#include "features/periodicity.h"
#include "features/running_normalizer.h"
#include "runtime/animate.h"
#include "runtime/motion_decoder.h"
#include "runtime/warp.h"

namespace vox::runtime {

// 1 frame (40 ms at 25 fps): with the default features' own look-ahead (~70 ms) the whole stays
// under the 120 ms a conversation tolerates (issue 24: uLipSync runs at ~64 ms, Audio2Face
// ~260 ms). docs/live.md gives the measured error at each lag.
inline constexpr int kDefaultLag = 1;

struct StreamOptions {
  // Frames of look-ahead of the decoder and eq. 3 past the features' own (see kDefaultLag).
  int lag = kDefaultLag;
  // Frames delivered together once `lag` more have arrived: 1 delivers each as soon as it can;
  // larger amortises the decoder's and the solver's backward passes over a batch.
  int block = 1;
  // The input's name in error messages.
  std::string name = "<stream>";
  void Validate() const;  // throws vox::OptionError
};

// One final frame.
struct StreamFrame {
  std::int64_t index = 0;
  double time = 0;                   // index / fps, seconds
  int state = 0;                     // the fixed-lag Viterbi state
  double confidence = 0;             // its fixed-lag posterior
  Eigen::RowVectorXd coefficients;   // K: the face-space position (gain applied)
  Eigen::RowVectorXd points;         // 2P: [x_0, y_0, ...] in the model's registered face
  // The audio's raw log energy (Animation::energy's units; NaN without an energy column) and
  // periodicity (NaN likewise) at this frame and at the frames past it already analysed (the
  // look-ahead the voicing may read), oldest first.
  std::vector<double> energy, periodicity;
};
using StreamCallback = std::function<void(const StreamFrame&)>;

// The Animator a stream runs on: `options` with the running normalisation (a stream has no
// utterance to normalise by) and without the phonetic stream (its decode needs the whole
// utterance; each state's Gaussian is marginalised to the acoustic features, exact). Throws
// vox::OptionError for --adapt, which listens to the input's first minute before animating.
Animator StreamingAnimator(const model::VoxfaceModel& model, AnimateOptions options);

class AnimationStream {
 public:
  // `animator` (not owned; from StreamingAnimator) must outlive the stream.
  AnimationStream(const Animator& animator, StreamOptions options, StreamCallback on_frame);
  ~AnimationStream();
  AnimationStream(const AnimationStream&) = delete;
  AnimationStream& operator=(const AnimationStream&) = delete;

  // Mono samples at the animator's analysis rate (open_options().target_rate), any count.
  // Calls on_frame for every frame that became final, in order.
  void Push(const float* samples, std::size_t count);
  // Ends the input: delivers the remaining frames (ceil(duration * fps) in all, as `animate`).
  // Throws vox::Error when the input was shorter than one frame.
  void Finish();

  std::int64_t samples() const { return samples_; }
  std::int64_t delivered() const { return delivered_; }
  // Seconds of audio past a frame's time needed before it is delivered: the features' own
  // look-ahead plus `lag` frames.
  double lookahead_seconds() const;

 private:
  class Sink;
  void Feed(const float* samples, std::size_t count);  // at the analysis rate, warped if so
  void OnFeatures(std::int64_t index, const double* values, double raw_energy);
  void Deliver(const MotionBlock& block);

  const Animator& animator_;
  StreamOptions options_;
  StreamCallback on_frame_;
  features::FeaturePipelineOptions features_;
  std::optional<audio::Resampler> warp_;  // the stored VTLN warp, when there is one
  std::unique_ptr<Sink> sink_;                  // the stream's rows
  std::unique_ptr<features::RunningNormalizingSink> normalizer_;  // in front of sink_
  std::unique_ptr<Sink> tap_;                   // the raw energy, in front of normalizer_
  std::unique_ptr<features::FeaturePipeline> pipeline_;
  std::optional<features::FramePeriodicity> periodicity_;
  MotionDecoder decoder_;
  std::deque<double> energies_;  // raw energies of the frames not yet delivered
  Eigen::MatrixXd row_, log_b_, scratch_;
  std::vector<float> warped_;
  std::vector<double> last_row_;  // the newest row, repeated to fit a warped input's frame count
  double last_energy_ = 0;
  double features_lookahead_ = 0;
  std::int64_t samples_ = 0, rows_ = 0, delivered_ = 0, want_rows_ = -1;
  int energy_column_ = -1;
  bool finished_ = false;
  StreamFrame frame_;
};

// Seconds of audio past video frame t's time (t / fps) the feature pipeline needs before it
// delivers frame t, in the steady state: measured by feeding it silence 1 ms at a time, through
// the VTLN warp's resampler when there is one (runtime/warp.h).
double FeatureLookahead(const features::FeaturePipelineOptions& options, int sample_rate,
                        const std::optional<Warp>& warp = std::nullopt);

}  // namespace vox::runtime
