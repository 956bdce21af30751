// LPC known answers: algorithms.md §5.2 Levinson and lpc2cep vectors, recovery of a synthetic
// AR(2) process, and finite output on digital silence.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "features/lpc.h"
#include "core/error.h"

namespace vox::features {
namespace {

TEST(LevinsonDurbin, MatchesAlgorithmsMdVector) {
  const double r[] = {1.0, 0.5, 0.2, 0.1};
  double a[4], tmp[4];
  const double e = LevinsonDurbin(r, 3, a, tmp);
  EXPECT_NEAR(a[0], 1.0, 1e-12);
  EXPECT_NEAR(a[1], -0.535714285714, 1e-11);
  EXPECT_NEAR(a[2], 0.085714285714, 1e-11);
  EXPECT_NEAR(a[3], -0.035714285714, 1e-11);
  EXPECT_NEAR(e, 0.745714285714, 1e-11);
}

TEST(LpcToCepstrum, SinglePoleGivesPowerSeries) {
  // 1/(1 - 0.9 z^-1): c_n = 0.9^n / n (algorithms.md §5.2).
  const double a[] = {1.0, -0.9, 0.0, 0.0};
  double c[4];
  LpcToCepstrum(a, 3, 4, c);
  EXPECT_NEAR(c[0], 0.0, 1e-12);
  EXPECT_NEAR(c[1], 0.9, 1e-12);
  EXPECT_NEAR(c[2], 0.405, 1e-12);
  EXPECT_NEAR(c[3], 0.243, 1e-12);
}

TEST(LpcComputer, RecoversAr2Coefficients) {
  // x[n] = 1.3 x[n-1] - 0.6 x[n-2] + e[n]  =>  A(z) = 1 - 1.3 z^-1 + 0.6 z^-2.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  const int n = 32000;
  std::vector<float> x(n);
  double x1 = 0.0, x2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = 1.3 * x1 - 0.6 * x2 + noise(rng);
    x[i] = static_cast<float>(v);
    x2 = x1;
    x1 = v;
  }
  LpcOptions options;
  options.order = 2;
  options.preemphasis = 0.0;  // pre-emphasis would change the process being fitted
  const LpcComputer lpc(options, n);
  auto scratch = lpc.MakeScratch();
  double a[3];
  const double error = lpc.Compute(x.data(), a, &scratch);
  EXPECT_NEAR(a[1], -1.3, 0.02);
  EXPECT_NEAR(a[2], 0.6, 0.02);
  EXPECT_GT(error, 0.0);
}

TEST(LpcComputer, DigitalSilenceIsFinite) {
  const LpcComputer lpc(LpcOptions{}, 400);
  auto scratch = lpc.MakeScratch();
  const std::vector<float> zeros(400, 0.0f);
  std::vector<double> a(13, 99.0);
  EXPECT_EQ(lpc.Compute(zeros.data(), a.data(), &scratch), 0.0);
  EXPECT_EQ(a[0], 1.0);
  for (int i = 1; i <= 12; ++i) EXPECT_EQ(a[i], 0.0);
}

TEST(LpcOptions, RejectsBadOrder) {
  LpcOptions options;
  options.order = 0;
  EXPECT_THROW(options.Validate(), Error);
}

}  // namespace
}  // namespace vox::features
