// The E-step, M-step and objective of (entropic) Baum-Welch, algorithms.md §1.11 steps 1-4.
// The E-step takes emission log-likelihoods, so state trimming can drop columns without
// re-evaluating the Gaussians.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/collective.h"
#include "hmm/forward_backward.h"
#include "hmm/gaussian_hmm.h"

namespace vox::hmm {

// Expected sufficient statistics summed over all sequences (step 1).
struct EStepStats {
  std::vector<Eigen::MatrixXd> gamma;  // per sequence, T_s x N state posteriors
  Eigen::MatrixXd transition_counts;   // N x N: sum_s sum_t xi_t(i, j)
  Eigen::VectorXd initial_counts;      // N: sum_s gamma_s(0, i)
  Eigen::VectorXd occupancy;           // N: sum_s sum_t gamma_s(t, i)
  double log_likelihood = 0;           // sum_s log P(X_s | model)
};

// The ranks of an MPI job share the sequences by frames (SequenceShard): a rank needs log_b only
// for the sequences it owns (the others may be T_s x 0: their rows are the shard's weights),
// and every rank gets every result.
std::vector<double> SequenceWeights(const std::vector<Eigen::MatrixXd>& sequences);
Shard SequenceShard(const std::vector<Eigen::MatrixXd>& sequences, const Collective& ranks);

// Forward-backward on every sequence; log_b[s] is T_s x N. Throws vox::Error if a sequence is
// impossible under the model. The sums are taken in sequence order on every rank, so `out` is
// the same bytes whatever the number of ranks.
void RunEStep(const GaussianHmm& model, const std::vector<Eigen::MatrixXd>& log_b,
              EStepStats& out, ForwardBackwardScratch& scratch, const Collective& ranks = SingleProcess());

// Sum over sequences of the forward log-likelihood (-inf if any is impossible), in sequence order.
double TotalLogLikelihood(const GaussianHmm& model, const std::vector<Eigen::MatrixXd>& log_b,
                          ForwardBackwardScratch& scratch, const Collective& ranks = SingleProcess());

// log P(theta) up to a constant: -Z [H(pi) + sum_j H(a_j.) + sum_i H(N(mu_i, K_i))] in nats.
// With the Gaussian entropy 1/2 log|2 pi e K_i| this equals the §1.11 step-2 prior
// Z sum a log a + Z sum pi log pi - (Z/2) sum log|K_i| plus -Z N D/2 log(2 pi e), a constant at
// fixed N that makes the value comparable across state trimming (§1.8). covariance_prior=false
// drops the Gaussian term.
double LogPrior(const GaussianHmm& model, double z, bool covariance_prior);

// Shannon entropy of a distribution in nats (0 log 0 = 0).
double EntropyNats(const Eigen::VectorXd& p);

struct MStepOptions {
  double z = 0;                   // prior weight; 0 = ML (conventional Baum-Welch)
  bool covariance_prior = true;   // see TrainOptions::covariance_prior
  double variance_floor = 1e-6;   // absolute smallest covariance eigenvalue
};

// Step 4: a_j. <- EntropicMap(sum_t xi_t(j, .), Z), pi <- EntropicMap(gamma_0, Z), Gaussians by
// §1.9. Rows (and states) with no evidence keep their previous values.
// The Gaussians' scatters are shared among `ranks` by state (FitGaussians).
GaussianHmm MStep(const GaussianHmm& model, const EStepStats& stats,
                  const std::vector<Eigen::MatrixXd>& data, const MStepOptions& options,
                  const Collective& ranks = SingleProcess());

// Step 3, §1.7: extinguishes transitions and initial probabilities of `model` (in place) whose
// test theta < exp(-(1/Z) dlogP/dtheta) fires, with the gradients xi/a and gamma_0/pi of the
// E-step `stats` at this very model. Returns the number of parameters set to 0.
int TrimModelParameters(GaussianHmm& model, const EStepStats& stats, double z);

// Number of non-zero transition probabilities.
int CountTransitions(const GaussianHmm& model);

// Throws std::logic_error (VOX_ASSERT) if any parameter is NaN/Inf: the per-iteration guard.
void AssertFiniteModel(const GaussianHmm& model);

}  // namespace vox::hmm
