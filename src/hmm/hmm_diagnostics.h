// Diagnostics of a trained HMM on data (algorithms.md §4): fit, ambiguity of the hidden state
// sequence and sparsity of the dynamics, the quantities TR-98-20 reports for entropic vs ML
// models ("entropy rate 0.0204 vs 1.0296", "perplexity 2.19"; which definition reproduces them is
// §4.3's open question, so all candidates are computed, in bits and nats).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian_hmm.h"
#include "hmm/markov_diagnostics.h"

namespace vox::hmm {

struct HmmDiagnostics {
  int frames = 0;                       // total over sequences
  double log_likelihood = 0;            // sum_s log P(X_s | model), nats
  double log_posterior = 0;             // log-likelihood + LogPrior(model, z), nats
  // §4.1 / §4.3 (a): H(S | X) / T, exact (Hernando et al. 2005), summed over sequences / frames.
  double conditional_entropy_nats = 0;  // total H(S|X) over all sequences
  double entropy_rate_nats = 0;         // per frame
  double entropy_rate_bits = 0;
  // §4.3 (b): -(1/T) sum_t sum_i gamma log gamma, an upper bound on the rate above.
  double occupancy_entropy_rate_nats = 0;
  double occupancy_entropy_rate_bits = 0;
  // exp(log P(X, s*) - log P(X)) over all sequences: the posterior probability of the Viterbi
  // path (1 = no ambiguity at all).
  double viterbi_log_probability = 0;   // sum_s log P(X_s, s*_s), nats
  double viterbi_posterior_mass = 0;
  // §4.2 (c) on the transition matrix: entropy rate under the stationary distribution,
  // perplexity (branching factor), dwell time, surviving states and non-zero transitions.
  MarkovDiagnostics markov;
};

// `z` and `covariance_prior` only enter log_posterior (pass the training values). Throws
// vox::Error on invalid model or data.
HmmDiagnostics DiagnoseHmm(const GaussianHmm& model, const std::vector<Eigen::MatrixXd>& data,
                           double z = 1.0, bool covariance_prior = true);

}  // namespace vox::hmm
