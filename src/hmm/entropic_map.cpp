// Entropic MAP of a multinomial (algorithms.md §1.2-1.6). Everything is solved in the scaled
// multiplier mu = lambda / Z, because for Z != 0 the problem depends only on r_i = omega_i / |Z|:
//   Z > 0:  theta_i = r_i / -W(-exp(x_i)),  x_i = log r_i + 1 + mu   (W_{-1}, or W_0 for one cell)
//   Z < 0:  theta_i = r_i /  W_0(exp(x_i))                            (all cells, §1.3)
// and in both cases log theta_i = w_i - 1 - mu (§1.2 check), used where r_i or w_i underflow.
// d theta_i / d mu = -theta_i / (1 + w_i), which is the §1.2 derivative theta^2/(omega - Z theta)
// rewritten without the cancellation in omega - Z theta.
#include "hmm/entropic_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace vox::hmm {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Largest accepted sum omega and |Z|: lambda ~ -sum omega - Z (1 - H) must stay finite (§1.2 eq. 3).
constexpr double kMaxMagnitude = 1e306;
// Prior weights this small relative to the evidence change theta by < 1e-300 relative: ML exactly,
// and r = omega/|Z| could overflow.
constexpr double kNegligiblePrior = 1e-300;
// Convergence of mu, relative: a few ulps, tighter than §1.4's 1e-13 since Newton is quadratic.
constexpr double kTol = 4 * kEps;
// Safety cap on evaluations; bisection alone needs < 2100 steps to exhaust a double bracket.
constexpr int kMaxEvaluations = 2200;

struct Cells {
  const Eigen::VectorXd& omega;
  Eigen::VectorXd log_r;  // log(omega_i / |Z|), -inf where omega_i = 0
  Eigen::VectorXd r;      // omega_i / |Z| (may be subnormal; never used when it is)
  bool positive_z;
  int w0_cell;            // Z > 0: cell evaluated on W_0, -1 for none
};

// theta from r and w: by division where both are normal doubles (error ~ eps); in logs where
// only r underflows (error ~ eps * |log theta|); by the identity log theta = w - 1 - mu where w
// itself underflows (W_0 cell with a tiny argument, or omega_i = 0 under Z < 0), where |mu| is
// small enough for the subtraction to be exact to ~eps * |mu|.
double Theta(double r, double log_r, double w, double mu) {
  if (std::isnormal(w)) {
    return std::isnormal(r) ? r / std::fabs(w) : std::exp(log_r - std::log(std::fabs(w)));
  }
  return std::exp(w - 1.0 - mu);
}

// Fills theta(mu); returns S(mu) - 1 and sets *derivative = dS/dmu (non-finite at a branch point).
double Evaluate(const Cells& c, double mu, Eigen::VectorXd& theta, double* derivative) {
  double sum = 0.0, dsum = 0.0;
  for (Eigen::Index i = 0; i < c.omega.size(); ++i) {
    double w;
    if (c.positive_z) {
      if (c.omega(i) == 0.0) { theta(i) = 0.0; continue; }  // extinct, §1.5
      const double x = std::min(c.log_r(i) + 1.0 + mu, -1.0);  // mu <= mu* keeps x <= -1
      w = (i == c.w0_cell) ? LambertW0OfNegExp(x) : LambertWm1OfNegExp(x);
    } else {
      // omega_i = 0 with Z < 0: w = 0 and theta_i = exp(-1 - mu) > 0 (§1.5).
      w = c.omega(i) == 0.0 ? 0.0 : LambertW0OfExp(c.log_r(i) + 1.0 + mu);
    }
    theta(i) = Theta(c.r(i), c.log_r(i), w, mu);
    sum += theta(i);
    dsum += -theta(i) / (1.0 + w);
  }
  *derivative = dsum;
  return sum - 1.0;
}

// Safeguarded Newton (Numerical Recipes' rtsafe) for f(mu) = 0 on a bracket [a, b] whose ends
// have opposite signs: a Newton step is taken when it stays inside the bracket and shrinks
// |f| fast enough, otherwise bisection (§1.4).
double SolveBracketed(const Cells& c, double a, double fa, double b, double start,
                      Eigen::VectorXd& theta, int* evaluations) {
  double neg = fa < 0 ? a : b, pos = fa < 0 ? b : a;  // ends with f < 0 and f > 0
  double mu = (start > std::min(a, b) && start < std::max(a, b)) ? start : 0.5 * (a + b);
  double dx_old = std::fabs(b - a), dx = dx_old;
  while (*evaluations < kMaxEvaluations) {
    double df;
    const double f = Evaluate(c, mu, theta, &df);
    ++*evaluations;
    if (f == 0.0) return mu;
    (f < 0 ? neg : pos) = mu;
    double next = mu - f / df;
    const bool newton_ok = std::isfinite(df) && df != 0.0 && (next - neg) * (next - pos) < 0 &&
                           std::fabs(2.0 * f) <= std::fabs(dx_old * df);
    dx_old = dx;
    if (!newton_ok) next = 0.5 * (neg + pos);
    dx = next - mu;
    const double tol = kTol * std::max(1.0, std::fabs(mu));
    if (std::fabs(dx) <= tol || std::fabs(pos - neg) <= tol) return next;
    mu = next;
  }
  return mu;
}

double EntropyOf(const Eigen::VectorXd& p) {
  double h = 0.0;
  for (double v : p) if (v > 0) h -= v * std::log(v);
  return h;
}

void Validate(const Eigen::VectorXd& omega, double z, double* total) {
  if (omega.size() == 0) Fail("entropic MAP: evidence vector is empty");
  if (!std::isfinite(z) || std::fabs(z) > kMaxMagnitude)
    Fail("entropic MAP: prior weight Z = {} is not finite or exceeds {}", z, kMaxMagnitude);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < omega.size(); ++i) {
    if (!std::isfinite(omega(i)) || omega(i) < 0)
      Fail("entropic MAP: evidence omega[{}] = {} is not a finite count >= 0", i, omega(i));
    sum += omega(i);
  }
  if (sum == 0.0) Fail("entropic MAP: evidence is all zero");
  if (!(sum <= kMaxMagnitude)) Fail("entropic MAP: evidence sum {} exceeds {}", sum, kMaxMagnitude);
  *total = sum;
}

}  // namespace

EntropicMapResult EntropicMap(const Eigen::VectorXd& omega, double z) {
  double total = 0.0;
  Validate(omega, z, &total);
  const Eigen::Index k = omega.size();
  EntropicMapResult out;
  out.theta.resize(k);
  Eigen::Index top = 0;  // largest evidence, lowest index on ties (deterministic W_0 cell, §1.3)
  for (Eigen::Index i = 1; i < k; ++i) if (omega(i) > omega(top)) top = i;
  const Eigen::Index live = (omega.array() > 0).count();

  if (z == 0.0 || std::fabs(z) < kNegligiblePrior * total) {  // maximum likelihood (§1.2)
    out.theta = omega / total;
    out.lambda = -total;
  } else if ((z > 0 && live == 1) || k == 1) {  // one live cell: theta one-hot, eq. (1) gives lambda
    out.theta.setZero();
    out.theta(top) = 1.0;
    out.lambda = -omega(top) - z;
    if (z > 0 && omega(top) < z) out.w0_cell = static_cast<int>(top);  // w = -omega/Z > -1
  } else {
    Cells c{omega, Eigen::VectorXd(k), Eigen::VectorXd(k), z > 0, -1};
    const double az = std::fabs(z);
    for (Eigen::Index i = 0; i < k; ++i) {
      c.log_r(i) = omega(i) > 0 ? std::log(omega(i)) - std::log(az)
                                : -std::numeric_limits<double>::infinity();
      c.r(i) = omega(i) / az;
    }
    const double sum_r = total / az;
    // Start from identity (3), mu = -sum omega/Z - 1 + H(theta), with H(theta) ~ H(omega/N).
    const double h_ml = EntropyOf(omega / total);
    double mu, df;
    if (z > 0) {
      const double mu_star = -c.log_r(top) - 2.0;  // W argument of the top cell at -1/e (§1.3)
      const double f_star = Evaluate(c, mu_star, out.theta, &df);
      out.iterations = 1;
      const double start = -sum_r - 1.0 + h_ml;
      if (f_star == 0.0) {
        mu = mu_star;
      } else if (f_star > 0) {  // S(mu*) >= 1: all cells on W_{-1}, S increasing on (-inf, mu*]
        // S(mu) <= sum r / (-x_top) (w <= x on W_{-1}), so -x_top = 2 sum r gives S <= 1/2.
        double lo = -c.log_r(top) - 1.0 - std::max(2.0 * sum_r, 1.0);
        double f_lo = Evaluate(c, lo, out.theta, &df);
        ++out.iterations;
        while (f_lo >= 0 && out.iterations < kMaxEvaluations) {  // only by rounding
          lo = mu_star - 2.0 * (mu_star - lo);
          f_lo = Evaluate(c, lo, out.theta, &df);
          ++out.iterations;
        }
        mu = SolveBracketed(c, lo, f_lo, mu_star, start, out.theta, &out.iterations);
      } else {  // weak evidence: the top cell on W_0, root in [-2, mu*] (theta_top <= 1, §1.3)
        c.w0_cell = static_cast<int>(top);
        out.w0_cell = c.w0_cell;
        const double lo = -3.0;  // theta_top(-3) = exp(w + 2) >= e > 1: S - 1 > 0 with margin
        const double f_lo = Evaluate(c, lo, out.theta, &df);
        ++out.iterations;
        // The top cell takes most of the mass: theta_top ~ 1 gives w_top ~ -r_top and, from
        // log theta = w - 1 - mu, mu ~ -1 - r_top (the identity-(3) start is poor here).
        mu = SolveBracketed(c, lo, f_lo, mu_star, -1.0 - c.r(top), out.theta, &out.iterations);
      }
    } else {
      // Z < 0: S decreasing in mu; by identity (3) with 0 <= H <= log K the root lies in
      // [sum r - 1, sum r - 1 + log K]. Widen by a margin so both ends have a strict sign.
      const double margin = 1.0 + 1e-12 * sum_r;
      double lo = sum_r - 1.0 - margin, hi = sum_r - 1.0 + std::log(double(k)) + margin;
      double f_lo = Evaluate(c, lo, out.theta, &df), f_hi = Evaluate(c, hi, out.theta, &df);
      out.iterations = 2;
      for (double step = margin; f_lo < 0 && out.iterations < kMaxEvaluations; step *= 2) {
        lo -= step;
        f_lo = Evaluate(c, lo, out.theta, &df);
        ++out.iterations;
      }
      for (double step = margin; f_hi > 0 && out.iterations < kMaxEvaluations; step *= 2) {
        hi += step;
        f_hi = Evaluate(c, hi, out.theta, &df);
        ++out.iterations;
      }
      mu = SolveBracketed(c, lo, f_lo, hi, sum_r - 1.0 + h_ml, out.theta, &out.iterations);
    }
    Evaluate(c, mu, out.theta, &df);  // theta at the final mu
    ++out.iterations;
    out.theta /= out.theta.sum();  // drift ~1e-15 (§1.4)
    out.lambda = z * mu;
  }

  for (Eigen::Index i = 0; i < k; ++i) {
    const double t = out.theta(i);
    if (t < std::numeric_limits<double>::min()) continue;
    const double r = omega(i) / t + z * (std::log(t) + 1.0) + out.lambda;
    out.residual = std::max(out.residual, std::fabs(r));
  }
  VOX_ASSERT(out.theta.allFinite() && std::isfinite(out.lambda) && std::isfinite(out.residual));
  return out;
}

}  // namespace vox::hmm
