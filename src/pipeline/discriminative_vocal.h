// A discriminative alternative to the vocal HMM's audio outputs, for `voxface eval` to measure
// what the voice-driven path would gain from the ridge baseline's strength, wide audio context:
// the hybrid HMM/ANN recipe (Bourlard & Morgan 1994) with ridge regression as the classifier.
// Training: the facial Viterbi path of every training clip (TR-98-20 §2.2's labels, the same the
// hard remap fits its Gaussians to) as one-hot targets, regressed on the audio features with
// ±k frames of context (eval::RidgeModel, k and λ by leave-clips-out CV). Decoding: the
// regression's outputs, floored and renormalised, are state posteriors p(s | audio window);
// divided by the state priors they are scaled likelihoods, and the facial state machine, the
// Viterbi search and eq. 3 run on them unchanged.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "eval/ridge.h"
#include "model/voxface_model.h"
#include "pipeline/clip_data.h"

namespace vox::pipeline {

class DiscriminativeVocal {
 public:
  // Throws vox::Error when the clips' features or points are not the model's.
  static DiscriminativeVocal Fit(const model::VoxfaceModel& model, const std::vector<ClipData>& train,
                                 const eval::RidgeOptions& options);
  // T x N emission log-likelihoods (up to a per-frame constant) for one clip's features.
  Eigen::MatrixXd LogLikelihoods(const Eigen::MatrixXd& features) const;

  const eval::RidgeModel& regression() const { return ridge_; }

 private:
  eval::RidgeModel ridge_;
  Eigen::RowVectorXd log_prior_;  // N
};

}  // namespace vox::pipeline
