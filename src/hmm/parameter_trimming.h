// Parameter extinction for multinomial rows (algorithms.md §1.7): drop theta_i when the gain in
// log prior from theta_i -> 0 exceeds the first-order loss in log-likelihood,
//   trim theta_i  if  theta_i < exp(-(1/Z) * dlogP(X|theta)/dtheta_i).
#pragma once

#include <Eigen/Core>

namespace vox::hmm {

// `gradient(i)` = dlogP(X|theta)/dtheta_i evaluated at the current theta (for a transition
// a_jk that is xi_jk / a_jk from the E-step at these parameters). Sets trimmed entries to exactly
// 0 and renormalises the row; never trims the last live entry; Z <= 0 trims nothing.
// Returns the number of entries trimmed.
int TrimParameters(Eigen::Ref<Eigen::VectorXd> theta, const Eigen::VectorXd& gradient, double z);

}  // namespace vox::hmm
