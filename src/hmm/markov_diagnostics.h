// Diagnostics of a Markov chain's transition matrix alone (algorithms.md §4.2): stationary
// distribution, entropy rate, perplexity (average branching factor), dwell time, sparsity.
#pragma once

#include <Eigen/Core>

namespace vox::hmm {

// Left eigenvector pi A = pi, sum pi = 1, for a row-stochastic A. For reducible or periodic
// chains returns the Cesaro average of pi_0 A^k from the uniform start (well defined always).
Eigen::VectorXd StationaryDistribution(const Eigen::MatrixXd& transition);

struct MarkovDiagnostics {
  double entropy_rate_nats = 0;  // -sum_i pi_i sum_j a_ij log a_ij
  double entropy_rate_bits = 0;
  double perplexity = 1;         // exp(entropy_rate_nats)
  double mean_dwell_frames = 1;  // sum_i pi_i / (1 - a_ii); a_ii = 1 counts as the chain length cap
  int states = 0;                // states with non-zero stationary mass or any live transition
  int transitions = 0;           // entries a_ij > 0
};

MarkovDiagnostics DiagnoseMarkovChain(const Eigen::MatrixXd& transition);

}  // namespace vox::hmm
