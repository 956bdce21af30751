// Parameter extinction (algorithms.md §1.7): deleting theta_i changes the log posterior by
// +(-Z theta_i log theta_i) in the prior and, to first order, by -theta_i dlogP/dtheta_i in the
// likelihood; delete when the sum is positive.
#include "hmm/parameter_trimming.h"

#include <cmath>

#include "core/error.h"

namespace vox::hmm {

int TrimParameters(Eigen::Ref<Eigen::VectorXd> theta, const Eigen::VectorXd& gradient, double z) {
  if (theta.size() != gradient.size())
    Fail("parameter trimming: {} parameters but {} gradient entries", theta.size(),
         gradient.size());
  if (!std::isfinite(z)) Fail("parameter trimming: prior weight Z = {} is not finite", z);
  Eigen::Index live = 0;
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    if (!std::isfinite(theta(i)) || theta(i) < 0)
      Fail("parameter trimming: theta[{}] = {} is not a finite probability", i, theta(i));
    if (theta(i) > 0) {
      if (std::isnan(gradient(i)))
        Fail("parameter trimming: gradient[{}] is NaN for a live parameter", i);
      ++live;
    }
  }
  if (z <= 0 || live == 0) return 0;

  // Entry i qualifies when Z log theta_i + gradient_i < 0 (the sign is tested apart from the
  // product so a tiny theta cannot underflow the decision); its deletion then has net gain
  // -theta_i (Z log theta_i + gradient_i) > 0, used only to pick the keeper.
  auto qualifies = [&](Eigen::Index i) { return z * std::log(theta(i)) + gradient(i) < 0; };
  auto gain = [&](Eigen::Index i) { return -theta(i) * (z * std::log(theta(i)) + gradient(i)); };
  Eigen::Index qualifying = 0, keeper = -1;  // keeper: least-gain live entry
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    if (theta(i) == 0) continue;
    if (qualifies(i)) ++qualifying;
    if (keeper < 0 || gain(i) < gain(keeper)) keeper = i;
  }
  if (qualifying < live) keeper = -1;  // some entry survives anyway: no exemption needed
  int trimmed = 0;
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    if (theta(i) > 0 && i != keeper && qualifies(i)) {
      theta(i) = 0.0;
      ++trimmed;
    }
  }
  if (trimmed > 0) theta /= theta.sum();
  return trimmed;
}

}  // namespace vox::hmm
