// Shared helpers for the HMM tests: brute-force enumeration over all state paths (the reference
// for forward-backward, Viterbi and the state-sequence entropy on tiny cases) and small models.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "hmm/gaussian_hmm.h"

namespace vox::hmm::testing {

struct BruteForce {
  double log_likelihood = 0;
  Eigen::MatrixXd gamma;     // T x N
  Eigen::MatrixXd xi_sum;    // N x N
  std::vector<int> best_path;
  double best_log_probability = 0;
  double conditional_entropy = 0;  // H(S|X), nats
};

// Enumerates all N^T paths (keep N^T small: T <= 6, N <= 3).
BruteForce Enumerate(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                     const Eigen::MatrixXd& log_b);

// A random N-state, D-dim Gaussian HMM (full covariances, dense transitions) from `seed`.
GaussianHmm RandomHmm(int states, int dims, unsigned long long seed);

// A 3-state, 2-D model with well-separated means (10 standard deviations apart) and sticky
// transitions, for recovery tests.
GaussianHmm SeparatedHmm();

// The discrete test HMM of algorithms.md §4.1 as log emission matrix for x = [0,0,1,2,1,0,2].
struct DiscreteCase {
  Eigen::VectorXd initial;
  Eigen::MatrixXd transition;
  Eigen::MatrixXd log_b;  // 7 x 3
};
DiscreteCase Section41Case();

}  // namespace vox::hmm::testing
