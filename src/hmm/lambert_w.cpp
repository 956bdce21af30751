// Real Lambert W on both branches for the entropic MAP (algorithms.md §1.5). Boost.Math does the
// well-conditioned middle of the range; arguments that would underflow or overflow a double are
// handled in log form, as Brand NC 1999 eqs. 38-39 suggest, but with Newton (quadratic) instead
// of the plain fixed point w <- x - log(-w).
#include <cmath>
#include <limits>

#include <boost/math/special_functions/lambert_w.hpp>

#include "core/error.h"
#include "hmm/entropic_map.h"

namespace vox::hmm {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kMinusInvE = -0.36787944117144233;  // -1/e rounded to nearest
// Below this x, exp(x) is within a factor e^-45 of the smallest normal double: switch to the log
// form so nothing underflows (§1.5 says "x < -745"; a margin keeps exp(x) a normal number).
constexpr double kLogFormBelow = -700.0;
// Above this x, exp(x) approaches DBL_MAX (e^709.78): solve w + log w = x instead.
constexpr double kLogFormAbove = 700.0;
// Rounding slack for arguments that should sit exactly on the branch point -1/e (or x = -1).
constexpr double kBranchSlack = 8 * kEps;

// Newton on g(w) = w + log(|w|) - x, g'(w) = 1 + 1/w. From the asymptotic start
// w0 = x - log|x| it converges quadratically in 2-4 steps for |x| >= 700.
double NewtonLogForm(double x, double w) {
  for (int it = 0; it < 50; ++it) {
    const double g = w + std::log(std::fabs(w)) - x;
    const double step = g / (1.0 + 1.0 / w);
    w -= step;
    if (std::fabs(step) <= 2 * kEps * std::fabs(w)) break;
  }
  return w;
}

}  // namespace

double LambertW0(double x) {
  if (std::isnan(x)) Fail("LambertW0: argument is NaN");
  if (x < kMinusInvE) {
    if (x >= kMinusInvE * (1 + kBranchSlack)) return -1.0;
    Fail("LambertW0: argument {} is below -1/e", x);
  }
  if (std::isinf(x)) return x;
  return boost::math::lambert_w0(x);
}

double LambertWm1(double x) {
  if (std::isnan(x)) Fail("LambertWm1: argument is NaN");
  if (x < kMinusInvE) {
    if (x >= kMinusInvE * (1 + kBranchSlack)) return -1.0;
    Fail("LambertWm1: argument {} is below -1/e", x);
  }
  if (x >= 0.0) Fail("LambertWm1: argument {} must be negative", x);
  // Subnormal arguments lose precision in Boost's series; the log form is exact there.
  if (x > -1e-300) return LambertWm1OfNegExp(std::log(-x));
  return boost::math::lambert_wm1(x);
}

double LambertWm1OfNegExp(double x) {
  if (std::isnan(x)) Fail("LambertWm1OfNegExp: argument is NaN");
  if (x > -1.0) {
    if (x <= -1.0 + kBranchSlack) return -1.0;
    Fail("LambertWm1OfNegExp: x = {} > -1 puts -exp(x) above -1/e", x);
  }
  if (std::isinf(x)) return x;  // W_{-1}(-0) = -inf
  if (x >= kLogFormBelow) return boost::math::lambert_wm1(std::max(-std::exp(x), kMinusInvE));
  return NewtonLogForm(x, x - std::log(-x));
}

double LambertW0OfNegExp(double x) {
  if (std::isnan(x)) Fail("LambertW0OfNegExp: argument is NaN");
  if (x > -1.0) {
    if (x <= -1.0 + kBranchSlack) return -1.0;
    Fail("LambertW0OfNegExp: x = {} > -1 puts -exp(x) above -1/e", x);
  }
  // W_0(z) = z - z^2 + ... : for tiny |z| the result is -exp(x) itself (0 once it underflows;
  // callers then use the identity log theta = w - 1 - lambda/Z, which needs no division by w).
  if (x < kLogFormBelow) return -std::exp(x);
  return boost::math::lambert_w0(std::max(-std::exp(x), kMinusInvE));
}

double LambertW0OfExp(double x) {
  if (std::isnan(x)) Fail("LambertW0OfExp: argument is NaN");
  if (x == -std::numeric_limits<double>::infinity()) return 0.0;
  if (std::isinf(x)) return x;
  if (x <= kLogFormAbove) return boost::math::lambert_w0(std::exp(x));
  return NewtonLogForm(x, x - std::log(x));
}

}  // namespace vox::hmm
