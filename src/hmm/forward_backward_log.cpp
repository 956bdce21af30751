// Log-space forward-backward: the reference the scaled form is tested against and its fallback
// on underflow (algorithms.md §1.11 step 1). Extinct transitions (a_ij = 0) are log 0 = -inf and
// drop out of every log-sum-exp.
#include <cmath>
#include <limits>

#include "core/error.h"
#include "hmm/forward_backward.h"

namespace vox::hmm {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// log(sum_k exp(v_k)) over a strided view, -inf if every term is -inf.
template <typename Vec>
double LogSumExp(const Vec& v) {
  const double m = v.maxCoeff();
  if (m == kNegInf) return kNegInf;
  return m + std::log((v.array() - m).exp().sum());
}

Eigen::MatrixXd SafeLog(const Eigen::MatrixXd& p) {
  return p.unaryExpr([](double x) { return x > 0 ? std::log(x) : kNegInf; });
}

}  // namespace

double LogSpaceForward(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                       const Eigen::MatrixXd& log_b, Eigen::MatrixXd& log_alpha) {
  ValidateInferenceInputs(initial, transition, log_b);
  const Eigen::Index n = initial.size(), t_len = log_b.rows();
  const Eigen::MatrixXd log_a = SafeLog(transition);
  const Eigen::VectorXd log_pi = SafeLog(initial);
  log_alpha.resize(t_len, n);
  log_alpha.row(0) = (log_pi + log_b.row(0).transpose()).transpose();
  // The sum stays an expression (no temporary vector): LogSumExp reads it twice, n terms each.
  // (A `terms` vector here also drew a false -Wuse-after-free from GCC 12 inside Eigen.)
  for (Eigen::Index t = 1; t < t_len; ++t)
    for (Eigen::Index j = 0; j < n; ++j)
      log_alpha(t, j) = LogSumExp(log_alpha.row(t - 1).transpose() + log_a.col(j)) + log_b(t, j);
  return LogSumExp(log_alpha.row(t_len - 1));
}

void ForwardBackwardLog(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                        const Eigen::MatrixXd& log_b, Posteriors& out) {
  const Eigen::Index n = initial.size(), t_len = log_b.rows();
  Eigen::MatrixXd log_alpha;
  out.log_likelihood = LogSpaceForward(initial, transition, log_b, log_alpha);
  out.gamma = Eigen::MatrixXd::Zero(t_len, n);
  out.xi_sum = Eigen::MatrixXd::Zero(n, n);
  if (!std::isfinite(out.log_likelihood)) return;
  const double log_p = out.log_likelihood;
  const Eigen::MatrixXd log_a = SafeLog(transition);
  Eigen::MatrixXd log_beta(t_len, n);
  log_beta.row(t_len - 1).setZero();
  Eigen::VectorXd terms(n);
  for (Eigen::Index t = t_len - 2; t >= 0; --t) {
    const Eigen::VectorXd next = log_b.row(t + 1).transpose() + log_beta.row(t + 1).transpose();
    for (Eigen::Index i = 0; i < n; ++i) {
      terms = log_a.row(i).transpose() + next;
      log_beta(t, i) = LogSumExp(terms);
    }
    // xi_t(i, j) = exp(log_alpha_t(i) + log a_ij + log b_j(t+1) + log_beta_{t+1}(j) - log P).
    for (Eigen::Index i = 0; i < n; ++i) {
      if (log_alpha(t, i) == kNegInf) continue;
      for (Eigen::Index j = 0; j < n; ++j) {
        const double v = log_alpha(t, i) + log_a(i, j) + next(j) - log_p;
        if (v > kNegInf) out.xi_sum(i, j) += std::exp(v);
      }
    }
  }
  out.gamma = (log_alpha + log_beta).array() - log_p;
  out.gamma = out.gamma.array().exp().matrix();
  // Rows sum to 1 up to rounding of log P; renormalise so callers see exact distributions.
  out.gamma.array().colwise() /= out.gamma.rowwise().sum().array();
}

}  // namespace vox::hmm
