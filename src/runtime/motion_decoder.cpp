#include "runtime/motion_decoder.h"

#include "core/error.h"

namespace vox::runtime {

MotionDecoder::MotionDecoder(const Animator& animator, hmm::FixedLagOptions window, std::string name,
                             MotionBlockCallback on_block)
    : animator_(animator),
      name_(std::move(name)),
      on_block_(std::move(on_block)),
      decoder_(animator.model_.vocal.initial, animator.model_.vocal.transition, window),
      trajectory_(animator.synthesizer_) {}

// The decoder's and the solver's errors name the input; what on_block_ throws leaves as thrown.
void MotionDecoder::Push(const double* log_b) {
  if (WithContext(name_, [&] { return decoder_.Push(log_b) && (Solve(decoder_.window()), true); })) on_block_(block_);
}

void MotionDecoder::Finish() {
  if (WithContext(name_, [&] { return decoder_.Finish() && (Solve(decoder_.window()), true); })) on_block_(block_);
}

void MotionDecoder::Solve(const hmm::DecodedWindow& w) {
  const model::VoxfaceModel& m = animator_.model_;
  const AnimateOptions& o = animator_.options_;
  if (o.soft) {
    trajectory_.Solve(w.first, w.gamma, w.decided, block_.coefficients);  // Voice Puppetry's occupancies
  } else {
    // TR-98-20 eq. 3 through the Viterbi states: one-hot occupancies.
    gamma_.setZero(w.gamma.rows(), w.gamma.cols());
    for (Eigen::Index k = 0; k < gamma_.rows(); ++k) gamma_(k, w.states[static_cast<std::size_t>(k)]) = 1.0;
    trajectory_.Solve(w.first, gamma_, w.decided, block_.coefficients);
  }
  // PCA coefficients are deviations from the mean face: scaling them scales the motion about it.
  if (o.gain != 1.0) block_.coefficients *= o.gain;
  block_.points = m.face_space.ToPoints(block_.coefficients);
  block_.first = w.first;
  block_.states.assign(w.states.begin(), w.states.begin() + w.decided);
  block_.confidence.resize(w.decided);
  for (Eigen::Index k = 0; k < w.decided; ++k) block_.confidence(k) = w.gamma(k, w.states[static_cast<std::size_t>(k)]);
  if (!block_.points.allFinite() || !block_.confidence.allFinite())
    Fail("frame {}: the synthesised trajectory is not finite (ill-conditioned facial covariances)", w.first);
}

}  // namespace vox::runtime
