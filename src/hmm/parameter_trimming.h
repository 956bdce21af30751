// Parameter extinction for multinomial rows (algorithms.md §1.7): drop theta_i when the gain in
// log prior from theta_i -> 0 exceeds the first-order loss in log-likelihood,
//   trim theta_i  if  theta_i < exp(-(1/Z) * dlogP(X|theta)/dtheta_i).
#pragma once

#include <Eigen/Core>

namespace vox::hmm {

// `gradient(i)` = dlogP(X|theta)/dtheta_i evaluated at the current theta (for a transition
// a_jk that is xi_jk / a_jk from the E-step at these parameters, §1.7 — not at the M-step's new
// theta, where the test degenerates to all-or-none). Sets trimmed entries to exactly 0 and, if
// anything was trimmed, renormalises the row; Z <= 0 trims nothing (no prior gain to win).
// Entries already 0 are ignored (their gradient may be anything, even NaN).
// Never trims the last live entry: if every live entry qualifies, the one whose deletion gains
// least, theta_i * (-Z log theta_i - gradient_i), survives (lowest index on ties).
// The test is evaluated as Z log theta_i + gradient_i < 0, so no exp() can overflow.
// Returns the number of entries trimmed. Throws vox::Error on a size mismatch, a negative or
// non-finite theta, or a NaN gradient on a live entry.
int TrimParameters(Eigen::Ref<Eigen::VectorXd> theta, const Eigen::VectorXd& gradient, double z);

}  // namespace vox::hmm
