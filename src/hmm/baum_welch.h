// Training of a Gaussian HMM by conventional (ML) or entropic Baum-Welch (algorithms.md §1.11,
// TR-98-20 §3 / Brand NC 1999). Per iteration k:
//   1. emission log-likelihoods and E-step at the model theta_k;
//   2. state trimming (§1.8) every trim_interval iterations while Z > 0, E-step again if any;
//   3. parameter extinction (§1.7) with the gradients of this E-step, kept only if the exact
//      log-posterior does not drop (E-step again to check);
//   4. record log-likelihood and log-posterior of theta_k (§1.11 step 2); stop if converged;
//   5. M-step (entropic MAP rows, §1.9 Gaussians) -> theta_{k+1}; Z follows the schedule (§1.10).
// At fixed Z the recorded log-posterior never decreases (MAP-EM plus posterior-raising trims).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian_hmm.h"
#include "hmm/train_options.h"

namespace vox::hmm {

struct TrainResult {
  GaussianHmm model;       // the last evaluated model (its scores are history.back())
  TrainingReport report;
  // Declared here and defined in baum_welch.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  TrainResult();
  TrainResult(const TrainResult&);
  TrainResult(TrainResult&&) noexcept;
  TrainResult& operator=(const TrainResult&);
  TrainResult& operator=(TrainResult&&) noexcept;
  ~TrainResult();
};

// Trains from the seeded initial model InitialHmm (k-means++ by default, or the random start of
// options.initialisation), so the entropic and the ML estimator start identical for the same
// options.seed and initialisation. data: one T_s x D matrix per sequence.
// Throws vox::Error on bad data (empty/NaN sequences, fewer frames than states) or options.
TrainResult TrainHmm(const std::vector<Eigen::MatrixXd>& data, const TrainOptions& options,
                     const ProgressCallback& progress = {});

// Same from a given starting model (options.states and the initialisation fields are ignored).
TrainResult TrainHmmFrom(const GaussianHmm& start, const std::vector<Eigen::MatrixXd>& data,
                         const TrainOptions& options, const ProgressCallback& progress = {});

}  // namespace vox::hmm
