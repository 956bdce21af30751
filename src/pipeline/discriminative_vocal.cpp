// Ridge-regression state posteriors as the vocal HMM's emissions (hybrid HMM/ANN decoding).
#include "pipeline/discriminative_vocal.h"

#include <cmath>

#include "core/error.h"
#include "hmm/gaussian_hmm.h"
#include "hmm/viterbi.h"
#include "pipeline/train.h"

namespace vox::pipeline {

namespace {

// A regression output is a probability estimate only roughly (it can be negative or above 1):
// outputs are floored before renormalising, so that a state the audio argues against keeps a
// likelihood ratio of ~1/100 and the state machine can still pass through it. The floor is this
// fraction of the state's prior, not of 1: divided by the prior (the scaled likelihood), a
// floored state then scores the same ratio whatever its frequency. A floor of 0.01 for every
// state gave the rarest states (prior ~1e-4) a ratio of ~100 wherever the regression said
// nothing, so on audio unlike the training clips (other speakers) Viterbi ran through them:
// err 1.035 and mouth_r -0.21 on grid-other (issue 22, point 7).
constexpr double kPosteriorFloor = 0.01;

}  // namespace

DiscriminativeVocal DiscriminativeVocal::Fit(const model::VoxfaceModel& m, const std::vector<ClipData>& train,
                                             const eval::RidgeOptions& options) {
  const int n = m.facial.States();
  const std::vector<Eigen::MatrixXd> obs = FacialObservations(m.face_space, train);
  const std::vector<Eigen::MatrixXd> log_b = hmm::EmissionLogLikelihoods(m.facial, obs);
  std::vector<Eigen::MatrixXd> targets;
  Eigen::RowVectorXd counts = Eigen::RowVectorXd::Zero(n);
  for (const Eigen::MatrixXd& lb : log_b) {
    const hmm::ViterbiPath path = hmm::Viterbi(m.facial.initial, m.facial.transition, lb);
    Eigen::MatrixXd onehot = Eigen::MatrixXd::Zero(lb.rows(), n);
    for (Eigen::Index t = 0; t < lb.rows(); ++t) {
      onehot(t, path.states[static_cast<std::size_t>(t)]) = 1;
      counts(path.states[static_cast<std::size_t>(t)]) += 1;
    }
    targets.push_back(std::move(onehot));
  }
  DiscriminativeVocal d;
  d.ridge_ = eval::RidgeModel::Fit(ClipFeatures(train), targets, options);
  // Add-one smoothing: a state never on a training path still has a prior.
  d.log_prior_ = ((counts.array() + 1) / (counts.sum() + n)).log().matrix();
  return d;
}

Eigen::MatrixXd DiscriminativeVocal::LogLikelihoods(const Eigen::MatrixXd& features) const {
  Eigen::MatrixXd p = ridge_.Predict(features);
  if (p.cols() != log_prior_.size())
    Fail("discriminative vocal: {} outputs for {} states", p.cols(), log_prior_.size());
  const Eigen::RowVectorXd floor = kPosteriorFloor * log_prior_.array().exp().matrix();
  for (Eigen::Index t = 0; t < p.rows(); ++t) {
    p.row(t) = p.row(t).cwiseMax(floor);
    p.row(t) /= p.row(t).sum();
  }
  return p.array().log().matrix().rowwise() - log_prior_;
}

}  // namespace vox::pipeline
