// Entropy of the hidden state sequence given the data (algorithms.md §4.1, §4.3 (a) and (b)):
// the exact conditional entropy H(S_0..T-1 | X) by the forward recursion of Hernando, Crespi &
// Cybenko (IEEE Trans. Inf. Theory 51(7), 2005), and the marginal occupancy entropy
// sum_t H(S_t | X), an upper bound. Both in nats; callers divide by T for a per-frame rate.
#pragma once

#include <Eigen/Core>

namespace vox::hmm {

// H(S|X) in nats for one sequence with emission log-likelihoods log_b (T x N). O(T N^2) time,
// O(N) extra memory besides the filtered forward pass; terms with p = 0 are skipped, which
// matters for sparse entropic models. Throws vox::Error if the sequence is impossible.
double ConditionalStateEntropy(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                               const Eigen::MatrixXd& log_b);

// Same from precomputed filtered forward probabilities alpha_hat(t, i) = P(s_t = i | x_0..t).
double ConditionalStateEntropyFromFiltered(const Eigen::MatrixXd& transition,
                                           const Eigen::MatrixXd& filtered);

// -sum_t sum_i gamma(t, i) log gamma(t, i), nats (gamma T x N state posteriors).
double OccupancyEntropy(const Eigen::MatrixXd& gamma);

}  // namespace vox::hmm
