// Diagnostics of a Markov chain's transition matrix alone (algorithms.md §4.2): stationary
// distribution, entropy rate, perplexity (average branching factor), dwell time, sparsity.
#pragma once

#include <Eigen/Core>

namespace vox::hmm {

// Left eigenvector pi A = pi, sum pi = 1, for a row-stochastic A (rows must sum to 1 within
// 1e-8; entries finite and >= 0, else vox::Error). For reducible or periodic chains returns the
// Cesaro limit of pi_0 A^k from the uniform start pi_0 = 1/N, which always exists: computed
// exactly (not by iterating) from the communicating classes of the graph a_ij > 0: each closed
// class C gets its own stationary vector (linear solve, periodicity is irrelevant) weighted by
// the probability that the uniform start ends up in C (transient absorption probabilities).
// Irreducible chains get their unique stationary distribution. Transient states get 0.
// O(N^3) time; meant for HMM-sized chains (N up to a few hundred).
Eigen::VectorXd StationaryDistribution(const Eigen::MatrixXd& transition);

struct MarkovDiagnosticsOptions {
  // An absorbing state (a_ii = 1) dwells forever; its dwell 1/(1 - a_ii) is capped here so the
  // figure stays finite. 1e6 frames (over 9 hours at 30 fps) is longer than any recording.
  double max_dwell_frames = 1e6;
  void Validate() const;  // throws vox::Error unless max_dwell_frames is finite and >= 1
};

struct MarkovDiagnostics {
  double entropy_rate_nats = 0;  // -sum_i pi_i sum_j a_ij log a_ij
  double entropy_rate_bits = 0;
  double perplexity = 1;         // exp(entropy_rate_nats) = 2^entropy_rate_bits
  double mean_row_entropy_nats = 0;  // unweighted mean over rows of -sum_j a_ij log a_ij (§4.2)
  // sum_i pi_i min(1/(1 - a_ii), max_dwell_frames): expected length of a stay that starts in a
  // state drawn from pi; absorbing states (a_ii = 1) count as max_dwell_frames.
  double mean_dwell_frames = 1;
  int states = 0;                // states with non-zero stationary mass (recurrent states)
  int transitions = 0;           // entries a_ij > 0
  int recurrent_classes = 0;     // closed communicating classes (1 for an irreducible chain)
  int absorbing_states = 0;      // states with a_ii = 1
};

MarkovDiagnostics DiagnoseMarkovChain(const Eigen::MatrixXd& transition);
MarkovDiagnostics DiagnoseMarkovChain(const Eigen::MatrixXd& transition,
                                      const MarkovDiagnosticsOptions& options);

}  // namespace vox::hmm
