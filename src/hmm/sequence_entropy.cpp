#include "hmm/sequence_entropy.h"

#include <cmath>

#include "core/error.h"
#include "hmm/forward_backward.h"

namespace vox::hmm {

double ConditionalStateEntropy(const Eigen::VectorXd& initial, const Eigen::MatrixXd& transition,
                               const Eigen::MatrixXd& log_b) {
  ForwardBackwardScratch scratch;
  Eigen::MatrixXd filtered;
  const double log_p = ForwardLogLikelihood(initial, transition, log_b, scratch, &filtered);
  if (!std::isfinite(log_p))
    Fail("state-sequence entropy: the sequence has probability 0 under the model");
  return ConditionalStateEntropyFromFiltered(transition, filtered);
}

double ConditionalStateEntropyFromFiltered(const Eigen::MatrixXd& transition,
                                           const Eigen::MatrixXd& filtered) {
  const Eigen::Index t_len = filtered.rows(), n = filtered.cols();
  VOX_ASSERT(transition.rows() == n && transition.cols() == n && t_len > 0);
  // h(s) = H(S_0..t-1 | S_t = s, x_0..t); h = 0 at t = 0.
  Eigen::VectorXd h = Eigen::VectorXd::Zero(n), next(n), joint(n);
  for (Eigen::Index t = 1; t < t_len; ++t) {
    for (Eigen::Index s = 0; s < n; ++s) {
      // p(r | s) = alpha_hat_{t-1}(r) a_rs / sum_r' alpha_hat_{t-1}(r') a_r's  (§4.1)
      joint = filtered.row(t - 1).transpose().cwiseProduct(transition.col(s));
      const double den = joint.sum();
      double acc = 0;
      if (den > 0)
        for (Eigen::Index r = 0; r < n; ++r) {
          const double p = joint(r) / den;
          if (p > 0) acc += p * (h(r) - std::log(p));
        }
      next(s) = acc;
    }
    h.swap(next);
  }
  double total = 0;
  for (Eigen::Index s = 0; s < n; ++s) {
    const double a = filtered(t_len - 1, s);
    if (a > 0) total += a * (h(s) - std::log(a));
  }
  return total;
}

double OccupancyEntropy(const Eigen::MatrixXd& gamma) {
  double h = 0;
  for (Eigen::Index t = 0; t < gamma.rows(); ++t)
    for (Eigen::Index i = 0; i < gamma.cols(); ++i)
      if (gamma(t, i) > 0) h -= gamma(t, i) * std::log(gamma(t, i));
  return h;
}

}  // namespace vox::hmm
