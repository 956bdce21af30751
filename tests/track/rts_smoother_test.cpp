// The constant-velocity RTS smoother: known answers (a straight line is kept exactly, noise on
// it is reduced, the filter's likelihood matches a direct computation), the ML noise choice
// follows the data (fast motion gets a large acceleration noise and keeps its speed; a still
// point is smoothed hard), outliers are down-weighted, gaps are held and segments restart.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "track/dlib/rts_smoother.h"

namespace vox::track {
namespace {

double Rms(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

TEST(RtsSmoother, KeepsAStraightLineExactly) {
  const int n = 50;
  std::vector<double> z(n), w(n, 1.0), out(n), scratch;
  for (int t = 0; t < n; ++t) z[t] = 3 + 0.7 * t;
  SmoothSeries(z.data(), w.data(), n, {0.25, 1e-4}, out.data(), &scratch);
  for (int t = 0; t < n; ++t) EXPECT_NEAR(out[t], z[t], 1e-6) << t;
}

TEST(RtsSmoother, ReducesWhiteNoiseOnSmoothMotion) {
  const int n = 200;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.5);
  std::vector<double> truth(n), z(n), w(n, 1.0), out(n), scratch;
  for (int t = 0; t < n; ++t) truth[t] = 10 * std::sin(2 * std::numbers::pi * t / 100), z[t] = truth[t] + noise(rng);
  SmoothSeries(z.data(), w.data(), n, {0.25, 0.01}, out.data(), &scratch);
  EXPECT_LT(Rms(out, truth), 0.5 * Rms(z, truth));
}

TEST(RtsSmoother, LikelihoodIsTheInnovationSumOfAKalmanFilter) {
  // Three frames by hand: the diffuse start takes x = z0, then x = z1 and v = z1 - z0; the third
  // frame is the first scored one (the two before only fix position and velocity).
  const double r = 0.5, q = 0.2;
  std::vector<double> z = {1.0, 2.0, 3.5}, w(3, 1.0), out(3), scratch;
  const double ll = SmoothSeries(z.data(), w.data(), 3, {r, q}, out.data(), &scratch);
  // After two fits the state is [z1, z1 - z0] with covariance [[r, r], [r, 2r + q/3]] (the
  // diffuse limit); predicting adds F P Fᵀ + Q, so P00 = r + 2r + (2r + q/3) + q/3.
  const double p00 = r + 2 * r + (2 * r + q / 3) + q / 3;
  const double s = p00 + r;
  const double e = z[2] - (z[1] + (z[1] - z[0]));
  EXPECT_NEAR(ll, -0.5 * (std::log(2 * std::numbers::pi * s) + e * e / s), 1e-6);
}

// Points of two groups: group 0 still (noise only), group 1 opening and closing fast.
struct TwoGroups {
  Eigen::MatrixXd x, y, truth_y;
  std::vector<int> groups = {0, 1};
  std::vector<uint8_t> found, start;
};

TwoGroups MakeTwoGroups(int n, double noise_sd, uint64_t seed) {
  TwoGroups g;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, noise_sd);
  g.x.setZero(n, 2);
  g.y.setZero(n, 2);
  g.truth_y.setZero(n, 2);
  for (int t = 0; t < n; ++t) {
    // A mouth opening 6 px over 4 frames, held, closed: speech-like.
    const double phase = std::fmod(t, 20.0);
    const double open = phase < 4 ? 6 * phase / 4 : phase < 10 ? 6 : phase < 14 ? 6 * (14 - phase) / 4 : 0;
    g.truth_y(t, 0) = 100, g.truth_y(t, 1) = 130 + open;
    for (int k = 0; k < 2; ++k) g.x(t, k) = 50 + noise(rng), g.y(t, k) = g.truth_y(t, k) + noise(rng);
  }
  g.found.assign(n, 1);
  g.start.assign(n, 0);
  return g;
}

TEST(RtsSmoother, MaximumLikelihoodSmoothsStillPointsHardAndKeepsFastOnesFast) {
  TwoGroups g = MakeTwoGroups(300, 0.3, 9);
  const Eigen::MatrixXd raw_y = g.y;
  Eigen::MatrixXd conf;
  const auto models = SmoothTracks(g.groups, {}, g.found, g.start, 60.0, {}, &g.x, &g.y, &conf);
  ASSERT_EQ(models.size(), 2u);
  EXPECT_LT(models[0].q, 0.1 * models[1].q) << "the still group's acceleration noise is far lower";
  EXPECT_NEAR(std::sqrt(models[0].r), 0.3, 0.15) << "the noise level is recovered";
  // The fast group keeps its speed: velocity error well under the raw fits'.
  double raw_v = 0, sm_v = 0, sm_err = 0, raw_err = 0;
  for (int t = 1; t < 300; ++t) {
    const double tv = g.truth_y(t, 1) - g.truth_y(t - 1, 1);
    raw_v += std::pow(raw_y(t, 1) - raw_y(t - 1, 1) - tv, 2);
    sm_v += std::pow(g.y(t, 1) - g.y(t - 1, 1) - tv, 2);
    sm_err += std::pow(g.y(t, 1) - g.truth_y(t, 1), 2);
    raw_err += std::pow(raw_y(t, 1) - g.truth_y(t, 1), 2);
  }
  EXPECT_LT(sm_v, raw_v);
  EXPECT_LT(sm_err, raw_err);
  EXPECT_GT(conf.minCoeff(), 0.0);
  EXPECT_LE(conf.maxCoeff(), 1.0);
}

TEST(RtsSmoother, RigidGroupKeepsItsFixedAcceleration) {
  TwoGroups g = MakeTwoGroups(200, 0.3, 3);
  Eigen::MatrixXd conf;
  SmootherOptions o;
  const auto models = SmoothTracks(g.groups, {0}, g.found, g.start, 60.0, o, &g.x, &g.y, &conf);
  EXPECT_NEAR(std::sqrt(models[0].q), o.rigid_accel_sd_iod * 60.0, 1e-9);
}

TEST(RtsSmoother, AnOutlierIsDownWeightedAndFlagged) {
  TwoGroups g = MakeTwoGroups(100, 0.2, 4);
  g.y(50, 0) += 15;  // one wild fit of the still point
  Eigen::MatrixXd conf;
  SmoothTracks(g.groups, {}, g.found, g.start, 60.0, {}, &g.x, &g.y, &conf);
  EXPECT_NEAR(g.y(50, 0), 100, 1.0) << "the smoothed track ignores it";
  EXPECT_LT(conf(50, 0), 0.01);
  EXPECT_GT(conf(49, 0), 0.5);
}

TEST(RtsSmoother, GapsHoldAndSegmentsRestart) {
  TwoGroups g = MakeTwoGroups(60, 0.1, 2);
  for (int t = 20; t < 30; ++t) g.found[t] = 0;
  g.start[30] = 1;
  // A jump at the segment start (a cut): nothing of it may leak back before it.
  for (int t = 30; t < 60; ++t) g.y(t, 0) += 40;
  Eigen::MatrixXd conf;
  SmoothTracks(g.groups, {}, g.found, g.start, 60.0, {}, &g.x, &g.y, &conf);
  for (int t = 20; t < 30; ++t) {
    EXPECT_EQ(conf(t, 0), 0.0);
    EXPECT_DOUBLE_EQ(g.y(t, 0), g.y(19, 0)) << "a frame without a fit holds the last smoothed one";
  }
  EXPECT_NEAR(g.y(19, 0), 100, 0.5);
  EXPECT_NEAR(g.y(30, 0), 140, 0.5);
  EXPECT_TRUE(g.y.allFinite() && g.x.allFinite());
}

TEST(RtsSmoother, BadOptionsAreRefused) {
  SmootherOptions o;
  o.measurement_sd_iod.clear();
  EXPECT_THROW(o.Validate(), std::exception);
  o = {};
  o.huber_k = 0;
  EXPECT_THROW(o.Validate(), std::exception);
}

}  // namespace
}  // namespace vox::track
