// Brand's entropic MAP estimate of a multinomial (algorithms.md §1.1-1.6):
//   theta* = argmax_theta  sum_i omega_i log theta_i - Z * H(theta),  sum theta = 1,
// solved in closed form through the Lambert W function (eq. 2 of §1.2) with a safeguarded
// root finder for the Lagrange multiplier lambda (§1.4).
#pragma once

#include <Eigen/Core>

namespace vox::hmm {

struct EntropicMapResult {
  Eigen::VectorXd theta;   // the estimate; sums to 1; theta_i = 0 exactly where omega_i = 0 and Z > 0
  double lambda = 0.0;     // Lagrange multiplier at the solution
  int w0_cell = -1;        // Z > 0: index of the one cell on the W_0 branch, or -1 if all are on
                           // W_{-1}. Always -1 for Z <= 0 (Z < 0 puts every cell on W_0, §1.3).
  int iterations = 0;      // root-finder evaluations of sum theta(lambda) used (0 for Z = 0)
  double residual = 0.0;   // max_i |omega_i/theta_i + Z(log theta_i + 1) + lambda| over live cells
                           // (theta_i a normal double); absolute, so it scales with sum omega
};

// omega: evidence (expected counts), all >= 0 and finite, not all zero, sum <= 1e306.
// Z: prior weight (Z = 1 Brand's entropic prior, Z = 0 maximum likelihood, Z < 0 maximum-entropy
// bias), finite with |Z| <= 1e306 so that lambda ~ -sum omega - Z(1 - H) stays finite.
// Z > 0 with weak evidence can have several symmetric maxima (§1.3); the tie is broken
// deterministically: the largest omega with the lowest index takes the W_0 branch.
// Throws vox::Error on invalid evidence. Never returns NaN or Inf.
EntropicMapResult EntropicMap(const Eigen::VectorXd& omega, double z);

// Lambert W on both real branches, with the log form for arguments that underflow (§1.5).
// Arguments outside the real domain (below -1/e beyond rounding; x >= 0 for W_{-1}) throw
// vox::Error.
double LambertW0(double x);
double LambertWm1(double x);
// W_{-1}(-exp(x)) for any x <= -1, computed without forming exp(x) (Brand NC 1999 eqs. 38-39).
double LambertWm1OfNegExp(double x);
// W_0(-exp(x)) for x <= -1; for x < -700 returns -exp(x) (the first term of the series), which
// may underflow to 0.
double LambertW0OfNegExp(double x);
// W_0(exp(x)) for any x, by Newton on w + log w = x where exp(x) would overflow (Z < 0 case).
double LambertW0OfExp(double x);

}  // namespace vox::hmm
