// Forward-backward inference on any HMM given its per-frame emission log-likelihoods
// log_b(t, i) = log p(x_t | s_t = i) (T x N). Taking log_b instead of a model lets the vocal HMM
// reuse the facial transitions with audio Gaussians (algorithms.md §2 step 3).
// Two numerically safe forms (algorithms.md §1.11 step 1):
//  * scaled (Rabiner): per-frame emission offsets and normalising factors c_t, log P = sum log c_t;
//    fast (one GEMM for the summed xi), but it can underflow when every reachable state's density
//    is ~e^-700 below the frame's best state;
//  * log-space: log-sum-exp recursions; slower (T N^2 exp/log), never underflows.
// ForwardBackward() runs the scaled form and falls back to log-space on underflow.
#pragma once

#include <Eigen/Core>

namespace vox::hmm {

struct Posteriors {
  Eigen::MatrixXd gamma;   // T x N: gamma(t, i) = P(s_t = i | X)
  Eigen::MatrixXd xi_sum;  // N x N: sum_{t<T-1} P(s_t = i, s_{t+1} = j | X), expected counts
  double log_likelihood = 0;  // log P(X | model), nats
};

// Caller-owned buffers, so repeated calls (EM iterations, many sequences) do not allocate.
struct ForwardBackwardScratch {
  Eigen::MatrixXd alpha, beta, b;  // N x T: frames are columns, contiguous per frame
  Eigen::VectorXd scale, offset;   // c_t and max_i log_b(t, i)
  Eigen::MatrixXd transposed;      // A^T
};

// Scaled recursion. Returns false (out unspecified) if a scale factor underflowed or the
// sequence is impossible under the model.
bool ForwardBackwardScaled(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                           const Eigen::MatrixXd& log_b, Posteriors& out,
                           ForwardBackwardScratch& scratch);
// Log-space recursion. out.log_likelihood is -inf if the sequence is impossible (then gamma and
// xi_sum are left zero).
void ForwardBackwardLog(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                        const Eigen::MatrixXd& log_b, Posteriors& out);

// Scaled with log-space fallback. Throws vox::Error if the sequence has probability 0.
void ForwardBackward(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                     const Eigen::MatrixXd& log_b, Posteriors& out,
                     ForwardBackwardScratch& scratch);
Posteriors ForwardBackward(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                           const Eigen::MatrixXd& log_b);

// Forward pass only: log P(X), or -inf if impossible. If `filtered` is given it receives the
// normalised forward probabilities alpha_hat(t, i) = P(s_t = i | x_0..x_t) (T x N).
double ForwardLogLikelihood(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                            const Eigen::MatrixXd& log_b, ForwardBackwardScratch& scratch,
                            Eigen::MatrixXd* filtered = nullptr);

// Log-space forward pass: log_alpha(t, i) = log P(x_0..x_t, s_t = i) (T x N); returns log P(X)
// (-inf if impossible).
double LogSpaceForward(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                       const Eigen::MatrixXd& log_b, Eigen::MatrixXd& log_alpha);

// Checks sizes: initial N, transition N x N, log_b T x N with T >= 1, no NaN / +Inf in log_b
// (-Inf is allowed: an impossible emission). Throws vox::Error.
void ValidateInferenceInputs(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                             const Eigen::MatrixXd& log_b);

}  // namespace vox::hmm
