// Gaussian log densities (batched triangular solve) and weighted fitting (§1.9, §2 remap).
#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/error.h"
#include "hmm/gaussian.h"

namespace vox::hmm {
namespace {

Gaussian Example() {
  Gaussian g;
  g.mean = Eigen::Vector3d(1.0, -2.0, 0.5);
  g.covariance.resize(3, 3);
  g.covariance << 2.0, 0.3, -0.2, 0.3, 1.0, 0.1, -0.2, 0.1, 0.5;
  return g;
}

TEST(GaussianDensity, BatchedMatchesDirectFormula) {
  const Gaussian g = Example();
  const GaussianDensity dens(g, "test");
  Eigen::MatrixXd x(4, 3);
  x << 1, -2, 0.5, 0, 0, 0, 3, 1, -1, -0.5, -2.5, 2;
  Eigen::VectorXd out(4);
  Eigen::MatrixXd scratch;
  dens.LogDensity(x, out, scratch);
  const Eigen::MatrixXd inv = g.covariance.inverse();
  const double log_det = std::log(g.covariance.determinant());
  for (int t = 0; t < 4; ++t) {
    const Eigen::VectorXd d = x.row(t).transpose() - g.mean;
    const double expect = -0.5 * (3 * std::log(2 * std::numbers::pi) + log_det + d.dot(inv * d));
    EXPECT_NEAR(out(t), expect, 1e-12);
    EXPECT_NEAR(dens.LogDensity(Eigen::VectorXd(x.row(t).transpose())), expect, 1e-12);
  }
  EXPECT_NEAR(dens.EntropyNats(), 0.5 * std::log(std::pow(2 * std::numbers::pi * std::numbers::e, 3) *
                                                 g.covariance.determinant()),
              1e-12);
}

TEST(GaussianDensity, SingularCovarianceIsAClearError) {
  Gaussian g = Example();
  g.covariance.row(2).setZero();
  g.covariance.col(2).setZero();  // rank 2
  EXPECT_THROW(GaussianDensity(g, "state 3"), vox::Error);
  try {
    GaussianDensity(g, "state 3");
  } catch (const vox::Error& e) {
    EXPECT_NE(std::string(e.what()).find("state 3"), std::string::npos);
  }
}

TEST(FitGaussians, WeightedMeanAndCovarianceKnownAnswer) {
  Eigen::MatrixXd x(4, 2);
  x << 0, 0, 2, 0, 0, 2, 2, 2;
  Eigen::MatrixXd w(4, 2);
  w << 1, 0, 1, 0, 1, 1, 1, 3;  // state 0: all equal; state 1: frames 2 and 3 with 1:3
  GaussianFitOptions o;
  o.variance_floor = 1e-9;
  const std::vector<Gaussian> g = FitGaussians({x}, {w}, o);
  EXPECT_LT((g[0].mean - Eigen::Vector2d(1, 1)).norm(), 1e-14);
  EXPECT_LT((g[0].covariance - Eigen::Matrix2d::Identity()).norm(), 1e-14);
  EXPECT_LT((g[1].mean - Eigen::Vector2d(1.5, 2)).norm(), 1e-14);
  EXPECT_NEAR(g[1].covariance(0, 0), 0.75, 1e-14);  // (1*2.25 + 3*0.25) / 4
  EXPECT_NEAR(g[1].covariance(1, 1), 1e-9, 1e-15);    // zero variance -> the floor
  // Entropic covariance prior (§1.9): denominator sum w + Z.
  o.z = 1.0;
  const std::vector<Gaussian> ge = FitGaussians({x}, {w}, o);
  EXPECT_NEAR(ge[0].covariance(0, 0), 4.0 / 5.0, 1e-14);
  // Hard paths give the same as one-hot weights.
  const std::vector<Gaussian> gp = FitGaussiansFromPaths({x}, {{0, 0, 1, 1}}, 2, {});
  EXPECT_LT((gp[1].mean - Eigen::Vector2d(1, 2)).norm(), 1e-14);
}

TEST(FitGaussians, UnsupportedStateUsesFallbackOrThrows) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(5, 2);
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(5, 2);
  w.col(0).setOnes();
  EXPECT_THROW(FitGaussians({x}, {w}, {}), vox::Error);
  const Gaussian old{Eigen::Vector2d(7, 7), Eigen::Matrix2d::Identity()};
  const std::vector<Gaussian> g = FitGaussians({x}, {w}, {}, {old, old});
  EXPECT_EQ(g[1].mean, old.mean);
}

TEST(FloorCovariance, ClampsEigenvaluesOnly) {
  Eigen::Matrix2d k;
  k << 1.0, 1.0, 1.0, 1.0;  // eigenvalues 2 and 0
  const Eigen::MatrixXd f = FloorCovariance(k, 0.1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(f);
  EXPECT_NEAR(eig.eigenvalues()(0), 0.1, 1e-14);
  EXPECT_NEAR(eig.eigenvalues()(1), 2.0, 1e-14);
  const Eigen::Matrix2d ok = Eigen::Matrix2d::Identity();
  EXPECT_EQ(FloorCovariance(ok, 0.1), Eigen::MatrixXd(ok));
}

}  // namespace
}  // namespace vox::hmm
