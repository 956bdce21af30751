// Fixed-lag inference over an HMM whose frames arrive one at a time (issue 24 point 1): frame t
// is decided once frame t + lag has arrived, from the emissions up to there.
//  * posteriors: fixed-lag forward-backward. The forward pass (in logs, as ForwardBackwardLog)
//    is causal and kept; at each decision the backward pass runs from the newest frame
//    (beta = 1 there, as if the input ended) down the pending frames, so every pending frame
//    gets a smoothed gamma: final for the decided ones, provisional for the rest;
//  * states: fixed-lag Viterbi, the back-pointers of the pending frames traced from the newest
//    frame's best state.
// With a lag at least the input's length everything is decided by Finish() over the whole
// sequence: the offline ForwardBackward and Viterbi (forward_backward.h, viterbi.h) exactly,
// up to rounding. Memory is O(N (lag + block)), whatever the input's length.
//
//   hmm::FixedLagDecoder d(hmm.initial, hmm.transition, {.lag = 2});
//   for (each frame's log_b row) if (d.Push(row.data())) use(d.window());
//   if (d.Finish()) use(d.window());
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace vox::hmm {

struct FixedLagOptions {
  // Frames of look-ahead before a frame is decided. 1 at 25 fps is 40 ms: the live default's
  // lag (runtime/stream.h says why); 0 decides each frame on arrival (filtering, no smoothing).
  int lag = 1;
  // Frames decided together once `lag` more have arrived: 1 for live output; larger amortises
  // the backward pass over the lag (a batch of `block` frames costs one pass of lag + block).
  int block = 1;
  void Validate() const;  // throws vox::OptionError
};

// The pending frames at a decision: rows [0, decided) are final and leave with this call.
struct DecodedWindow {
  std::int64_t first = 0;     // the absolute index of row 0
  Eigen::MatrixXd gamma;      // W x N: P(s_t = i | frames up to the newest)
  std::vector<int> states;    // W: the fixed-lag Viterbi path over them
  Eigen::Index decided = 0;   // how many leading rows are final
};

class FixedLagDecoder {
 public:
  // Throws vox::Error on inconsistent sizes or probabilities (ValidateInferenceInputs' rules).
  FixedLagDecoder(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition, FixedLagOptions options);

  // Adds the next frame's emission log-likelihoods (N values; -inf allowed, NaN / +inf not).
  // True when frames were decided: window() holds them. Throws vox::Error when no state path can
  // produce the frames so far.
  bool Push(const double* log_b);
  // Ends the input: decides every pending frame. False when none was pending.
  bool Finish();
  const DecodedWindow& window() const { return window_; }
  std::int64_t frames() const { return pushed_; }

 private:
  void Decide(Eigen::Index count);

  FixedLagOptions options_;
  Eigen::Index n_;
  Eigen::VectorXd log_initial_;
  Eigen::MatrixXd log_a_, log_a_rows_;  // log A, and its transpose
  Eigen::MatrixXd a_, a_t_;              // A and its transpose (LagLogProduct)
  // Pending frames [first_, pushed_), column k = frame first_ + k (N x capacity, shifted down as
  // frames are decided): log alpha normalised per frame, the emissions, the back-pointers.
  Eigen::MatrixXd log_alpha_, lb_;
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic> back_;
  // alpha_prev_: the log alpha of the frame before the newest (the last decided one after Decide).
  Eigen::VectorXd alpha_prev_, log_beta_, delta_, viterbi_, next_, candidate_, column_, p_, q_;
  std::int64_t first_ = 0, pushed_ = 0;
  DecodedWindow window_;
};

}  // namespace vox::hmm
