// Viterbi decoding (most probable state path) from per-frame emission log-likelihoods
// log_b (T x N), so the vocal HMM can decode audio with the facial transitions (TR-98-20 §3 used
// the Viterbi path; algorithms.md §2 step 3).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace vox::hmm {

struct ViterbiPath {
  std::vector<int> states;      // s*_t, t = 0..T-1
  double log_probability = 0;   // log P(X, s* | model), nats
};

// Caller-owned buffers so repeated decoding does not allocate.
struct ViterbiScratch {
  Eigen::MatrixXd log_a;                                   // log transition, -inf where extinct
  Eigen::VectorXd delta, next, candidate;                  // per-frame best log scores
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic> back; // N x T back-pointers
};

// Ties are broken toward the lowest state index, so the result is deterministic. Throws
// vox::Error if the sequence has probability 0 under the model.
void Viterbi(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
             const Eigen::MatrixXd& log_b, ViterbiPath& out, ViterbiScratch& scratch);
ViterbiPath Viterbi(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                    const Eigen::MatrixXd& log_b);

// log P(X, path | model) of a given path (-inf if it uses an extinct transition).
double PathLogProbability(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                          const Eigen::MatrixXd& log_b, const std::vector<int>& path);

}  // namespace vox::hmm
