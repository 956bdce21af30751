// The runtime's back half, one frame's emissions at a time (TR-98-20 §2.3; issue 24 point 1):
//   the vocal HMM's emission log-likelihoods of each frame -> fixed-lag forward-backward and
//   Viterbi (hmm/fixed_lag.h) -> eq. 3 over a sliding window (synth/sliding_trajectory.h) ->
//   the face-space trajectory and points of every frame that became final, block by block.
// A live stream (stream.h) runs it with a lag of a frame or two; offline `animate`
// (Animator::RunBlocks) with kOfflineWindow, past which the truncated future no longer reaches
// a frame: both recursions' forward halves are exact as they go, and only the backward pass
// starts from the window's newest frame as if the input ended there, an influence that decays
// geometrically with distance (docs/live.md gives the measured difference). An input no longer
// than lag + block frames is decided whole by Finish(): the whole-utterance result itself.
//
//   runtime::MotionDecoder d(animator, {.lag = 250, .block = 1000}, "speech.wav", [](const MotionBlock& b) { ... });
//   for (each frame) d.Push(log_b_row);   // the vocal HMM's N values
//   d.Finish();
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hmm/fixed_lag.h"
#include "runtime/animate.h"
#include "synth/sliding_trajectory.h"

namespace vox::runtime {

// Frames [first, first + size()) of the motion, final.
struct MotionBlock {
  std::int64_t first = 0;
  std::vector<int> states;       // the fixed-lag Viterbi states
  Eigen::VectorXd confidence;    // each one's fixed-lag posterior
  Eigen::MatrixXd coefficients;  // n x K: face-space positions (gain applied)
  Eigen::MatrixXd points;        // n x 2P: [x_0, y_0, ...] in the model's registered face
  Eigen::Index size() const { return static_cast<Eigen::Index>(states.size()); }
};
using MotionBlockCallback = std::function<void(const MotionBlock&)>;

class MotionDecoder {
 public:
  // `animator` (not owned) must outlive the decoder; its options choose the soft or hard
  // trajectory and the gain. `name`: the input's, in error messages.
  MotionDecoder(const Animator& animator, hmm::FixedLagOptions window, std::string name,
                MotionBlockCallback on_block);
  // The next frame's N emission log-likelihoods; calls on_block when frames became final.
  void Push(const double* log_b);
  // Ends the input: the remaining frames, decided over the input's true end.
  void Finish();
  std::int64_t frames() const { return decoder_.frames(); }

 private:
  // The window's decided frames into block_.
  void Solve(const hmm::DecodedWindow& window);

  const Animator& animator_;
  std::string name_;
  MotionBlockCallback on_block_;
  hmm::FixedLagDecoder decoder_;
  synth::SlidingTrajectory trajectory_;
  Eigen::MatrixXd gamma_;
  MotionBlock block_;
};

}  // namespace vox::runtime
