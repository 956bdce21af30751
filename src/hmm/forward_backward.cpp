// Scaled forward-backward (Rabiner 1989 §V.A) with per-frame emission offsets; algorithms.md §1.11.
#include "hmm/forward_backward.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace vox::hmm {
namespace {

// Below this a scale factor has lost most of its precision (denormals start at ~2.2e-308).
constexpr double kMinScale = 1e-280;

// b(:, t) = exp(log_b(t, :) - offset_t), offset_t = max_i log_b(t, i). False if a frame has no
// possible state.
bool PrepareEmissions(const Eigen::MatrixXd& log_b, ForwardBackwardScratch& s) {
  const Eigen::Index t_len = log_b.rows();
  s.offset = log_b.rowwise().maxCoeff();
  if (!s.offset.allFinite()) return false;
  s.b.resize(log_b.cols(), t_len);
  s.b = (log_b.colwise() - s.offset).transpose().array().exp().matrix();
  return true;
}

// Forward pass into s.alpha (N x T, normalised per frame). Returns log P(X) or NaN on underflow.
double ScaledForward(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                     ForwardBackwardScratch& s) {
  const Eigen::Index n = initial.size(), t_len = s.b.cols();
  s.transposed = transition.transpose();
  s.alpha.resize(n, t_len);
  s.scale.resize(t_len);
  double log_p = 0;
  for (Eigen::Index t = 0; t < t_len; ++t) {
    if (t == 0)
      s.alpha.col(0) = initial.cwiseProduct(s.b.col(0));
    else
      s.alpha.col(t).noalias() = s.transposed * s.alpha.col(t - 1);
    if (t > 0) s.alpha.col(t).array() *= s.b.col(t).array();
    const double c = s.alpha.col(t).sum();
    if (!(c > kMinScale) || !std::isfinite(c)) return std::numeric_limits<double>::quiet_NaN();
    s.alpha.col(t) /= c;
    s.scale(t) = c;
    log_p += std::log(c) + s.offset(t);
  }
  return log_p;
}

}  // namespace

void ValidateInferenceInputs(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                             const Eigen::MatrixXd& log_b) {
  const Eigen::Index n = initial.size();
  if (n == 0) Fail("HMM inference: no states");
  if (transition.rows() != n || transition.cols() != n)
    Fail("HMM inference: transition matrix is {}x{} for {} states", transition.rows(),
         transition.cols(), n);
  if (log_b.cols() != n)
    Fail("HMM inference: emission matrix has {} columns for {} states", log_b.cols(), n);
  if (log_b.rows() == 0) Fail("HMM inference: empty sequence (0 frames)");
  if (!initial.allFinite() || !transition.allFinite() || (initial.array() < 0).any() ||
      (transition.array() < 0).any())
    Fail("HMM inference: initial/transition probabilities must be finite and non-negative");
  for (Eigen::Index t = 0; t < log_b.rows(); ++t)
    for (Eigen::Index i = 0; i < n; ++i)
      if (std::isnan(log_b(t, i)) || log_b(t, i) == std::numeric_limits<double>::infinity())
        Fail("HMM inference: emission log-likelihood at frame {}, state {} is {}", t, i,
             log_b(t, i));
}

bool ForwardBackwardScaled(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                           const Eigen::MatrixXd& log_b, Posteriors& out,
                           ForwardBackwardScratch& s) {
  ValidateInferenceInputs(initial, transition, log_b);
  if (!PrepareEmissions(log_b, s)) return false;
  const double log_p = ScaledForward(initial, transition, s);
  if (!std::isfinite(log_p)) return false;
  const Eigen::Index n = initial.size(), t_len = log_b.rows();
  s.beta.resize(n, t_len);
  s.beta.col(t_len - 1).setOnes();
  for (Eigen::Index t = t_len - 2; t >= 0; --t) {
    // Overwrite b(:, t+1) with b .* beta / c: needed by beta_t now and by the xi GEMM below.
    s.b.col(t + 1).array() *= s.beta.col(t + 1).array() / s.scale(t + 1);
    s.beta.col(t).noalias() = transition * s.b.col(t + 1);
  }
  // gamma_t = alpha_hat_t .* beta_hat_t (sums to 1 up to rounding; renormalise anyway).
  s.beta.array() *= s.alpha.array();
  s.beta.array().rowwise() /= s.beta.colwise().sum().array();
  out.gamma = s.beta.transpose();
  // xi_sum(i, j) = a_ij sum_t alpha_hat_t(i) b_j(t+1) beta_hat_{t+1}(j) / c_{t+1}: one GEMM.
  if (t_len > 1)
    out.xi_sum = transition.cwiseProduct(s.alpha.leftCols(t_len - 1) *
                                         s.b.rightCols(t_len - 1).transpose());
  else
    out.xi_sum = Eigen::MatrixXd::Zero(n, n);
  out.log_likelihood = log_p;
  return out.gamma.allFinite() && out.xi_sum.allFinite();
}

void ForwardBackward(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                     const Eigen::MatrixXd& log_b, Posteriors& out,
                     ForwardBackwardScratch& scratch) {
  if (ForwardBackwardScaled(initial, transition, log_b, out, scratch)) return;
  ForwardBackwardLog(initial, transition, log_b, out);
  if (!std::isfinite(out.log_likelihood))
    Fail("HMM inference: the sequence has probability 0 under the model (no state path can "
         "produce it)");
}

Posteriors ForwardBackward(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                           const Eigen::MatrixXd& log_b) {
  Posteriors out;
  ForwardBackwardScratch scratch;
  ForwardBackward(initial, transition, log_b, out, scratch);
  return out;
}

double ForwardLogLikelihood(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                            const Eigen::MatrixXd& log_b, ForwardBackwardScratch& s,
                            Eigen::MatrixXd* filtered) {
  ValidateInferenceInputs(initial, transition, log_b);
  if (PrepareEmissions(log_b, s)) {
    const double log_p = ScaledForward(initial, transition, s);
    if (std::isfinite(log_p)) {
      if (filtered) *filtered = s.alpha.transpose();
      return log_p;
    }
  }
  // Underflow or an impossible frame: the log-space pass decides (posteriors give alpha_hat
  // only through gamma, so recompute the filtered forward in log space).
  Eigen::MatrixXd log_alpha;
  const double log_p = LogSpaceForward(initial, transition, log_b, log_alpha);
  if (filtered && std::isfinite(log_p)) {
    filtered->resize(log_b.rows(), initial.size());
    for (Eigen::Index t = 0; t < log_b.rows(); ++t) {
      const double m = log_alpha.row(t).maxCoeff();
      Eigen::RowVectorXd row = (log_alpha.row(t).array() - m).exp().matrix();
      filtered->row(t) = row / row.sum();
    }
  }
  return log_p;
}

}  // namespace vox::hmm
