#include "eval/figure8_data.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace vox::eval {
namespace {

TEST(Figure8Data, DeterministicFromSeed) {
  Figure8Options options;
  options.frames = 200;
  const Figure8Data a = MakeFigure8(options), b = MakeFigure8(options);
  EXPECT_EQ(a.noisy, b.noisy);
  EXPECT_EQ(a.observations, b.observations);
  options.seed = 2;
  const Figure8Data c = MakeFigure8(options);
  EXPECT_EQ(a.clean, c.clean);
  EXPECT_GT((a.noisy - c.noisy).cwiseAbs().maxCoeff(), 0.01);
}

TEST(Figure8Data, CleanCurveIsTheLissajousEight) {
  Figure8Options options;
  options.frames = 120;
  options.period_frames = 40;
  const Figure8Data d = MakeFigure8(options);
  ASSERT_EQ(d.clean.rows(), 120);
  ASSERT_EQ(d.clean.cols(), 2);
  for (int t = 0; t < 120; ++t) {
    const double th = 2 * M_PI * t / 40.0;
    EXPECT_NEAR(d.clean(t, 0), std::sin(th), 1e-15);
    EXPECT_NEAR(d.clean(t, 1), 0.5 * std::sin(2 * th), 1e-15);
  }
  // Periodic with the configured period, and the curve crosses itself at the origin.
  EXPECT_LT((d.clean.row(0) - d.clean.row(40)).norm(), 1e-12);
  EXPECT_LT((d.clean.row(20) - d.clean.row(0)).norm(), 1e-12);
}

TEST(Figure8Data, ObservationsAreNoisyPositionsAndTheirDifferences) {
  Figure8Options options;
  options.frames = 4000;
  options.noise_sigma = 0.05;
  const Figure8Data d = MakeFigure8(options);
  ASSERT_EQ(d.observations.cols(), 4);
  EXPECT_EQ(d.observations.leftCols(2), d.noisy);
  for (int t = 1; t < options.frames; ++t)
    EXPECT_EQ(d.observations.row(t).tail(2), d.noisy.row(t) - d.noisy.row(t - 1));
  // Noise level: sample standard deviation within 5 % of sigma over 8000 draws.
  const Eigen::MatrixXd e = d.noisy - d.clean;
  const double sd = std::sqrt(e.squaredNorm() / static_cast<double>(e.size()));
  EXPECT_NEAR(sd, 0.05, 0.0025);
  EXPECT_NEAR(RmsError(d.noisy, d.clean), 0.05 * std::sqrt(2.0), 0.004);
}

TEST(Figure8Data, NoiselessVelocitiesIncludeThePreRollFrame) {
  Figure8Options options;
  options.frames = 10;
  options.noise_sigma = 0;
  options.phase = 0.3;
  const Figure8Data d = MakeFigure8(options);
  EXPECT_EQ(d.noisy, d.clean);
  const Eigen::Vector2d expected =
      Figure8Point(0.3) - Figure8Point(0.3 - 2 * M_PI / options.period_frames);
  EXPECT_NEAR(d.observations(0, 2), expected.x(), 1e-15);
  EXPECT_NEAR(d.observations(0, 3), expected.y(), 1e-15);
}

TEST(Figure8Data, RejectsBadOptions) {
  EXPECT_THROW(MakeFigure8({.frames = 0}), Error);
  EXPECT_THROW(MakeFigure8({.period_frames = 0}), Error);
  EXPECT_THROW(MakeFigure8({.noise_sigma = -1}), Error);
  EXPECT_THROW(RmsError(Eigen::MatrixXd(2, 2), Eigen::MatrixXd(3, 2)), Error);
}

}  // namespace
}  // namespace vox::eval
