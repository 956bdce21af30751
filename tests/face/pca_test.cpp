#include "face/pca.h"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/QR>

#include "core/error.h"

namespace vox::face {
namespace {

// T x D data with decreasing variance per latent direction, rotated by a random orthogonal map.
Eigen::MatrixXd LowRankData(int t, int d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd latent(t, d), q(d, d);
  for (int r = 0; r < t; ++r)
    for (int c = 0; c < d; ++c) latent(r, c) = n(rng) * std::pow(0.5, c);
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) q(r, c) = n(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(q);
  Eigen::MatrixXd rot = qr.householderQ();
  return (latent * rot.transpose()).rowwise() + Eigen::RowVectorXd::LinSpaced(d, 10, 20);
}

TEST(Pca, KeepingAllComponentsReconstructsExactly) {
  const Eigen::MatrixXd x = LowRankData(200, 6, 1);
  PcaOptions o;
  o.variance_fraction = 1.0;
  const Pca p = Pca::Fit(x, o);
  EXPECT_EQ(p.components(), 6);
  EXPECT_LT((p.Reconstruct(p.Project(x)) - x).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(p.kept_fraction(), 1.0, 1e-12);
}

TEST(Pca, KeepsSmallestKReachingTheFraction) {
  const Eigen::MatrixXd x = LowRankData(500, 8, 2);
  const Pca p = Pca::Fit(x, PcaOptions{});
  ASSERT_GE(p.components(), 1);
  EXPECT_GE(p.kept_fraction(), 0.98);
  const double without_last = (p.variances().sum() - p.variances()(p.components() - 1)) /
                              p.total_variance();
  EXPECT_LT(without_last, 0.98);
  for (int k = 1; k < p.components(); ++k) EXPECT_GE(p.variances()(k - 1), p.variances()(k));
  // Projected coefficients are uncorrelated with the eigenvalues as their variances (ML scale).
  const Eigen::MatrixXd y = p.Project(x);
  const Eigen::MatrixXd cov = y.transpose() * y / static_cast<double>(y.rows());
  EXPECT_TRUE(cov.isApprox(Eigen::MatrixXd(p.variances().asDiagonal()), 1e-9));
}

TEST(Pca, MaxComponentsCaps) {
  PcaOptions o;
  o.max_components = 2;
  EXPECT_EQ(Pca::Fit(LowRankData(300, 8, 3), o).components(), 2);
}

TEST(Pca, SignConventionIsDeterministic) {
  const Eigen::MatrixXd x = LowRankData(300, 5, 4);
  const Pca a = Pca::Fit(x, PcaOptions{});
  const Pca b = Pca::Fit(Eigen::MatrixXd(x.colwise().reverse()), PcaOptions{});  // same frames, reordered
  ASSERT_EQ(a.components(), b.components());
  for (int c = 0; c < a.components(); ++c) {
    Eigen::Index arg;
    a.basis().col(c).cwiseAbs().maxCoeff(&arg);
    EXPECT_GT(a.basis()(arg, c), 0);
  }
  EXPECT_LT((a.basis() - b.basis()).cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::MatrixXd neg = -x;  // flipping the data must not flip the stored basis
  EXPECT_LT((Pca::Fit(neg, PcaOptions{}).basis() - a.basis()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Pca, PooledSequencesEqualOneMatrix) {
  const Eigen::MatrixXd x = LowRankData(100, 4, 5);
  const Pca whole = Pca::Fit(x, PcaOptions{});
  const Pca split = Pca::Fit(std::vector<Eigen::MatrixXd>{x.topRows(30), x.bottomRows(70)}, PcaOptions{});
  EXPECT_LT((whole.basis() - split.basis()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((whole.mean() - split.mean()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Pca, RejectsBadInput) {
  EXPECT_THROW(Pca::Fit(Eigen::MatrixXd(0, 4), PcaOptions{}), Error);
  EXPECT_THROW(Pca::Fit(Eigen::MatrixXd::Ones(10, 3), PcaOptions{}), Error);  // no variance
  Eigen::MatrixXd nan = LowRankData(10, 3, 6);
  nan(2, 1) = std::nan("");
  EXPECT_THROW(Pca::Fit(nan, PcaOptions{}), Error);
  PcaOptions o;
  o.variance_fraction = 1.5;
  EXPECT_THROW(o.Validate(), Error);
  const Pca p = Pca::Fit(LowRankData(50, 3, 7), PcaOptions{});
  EXPECT_THROW(p.Project(Eigen::MatrixXd::Zero(2, 4)), Error);
  EXPECT_THROW(Pca::FromParts(p.mean(), 2 * p.basis(), p.variances(), p.total_variance()), Error);
  const Pca q = Pca::FromParts(p.mean(), p.basis(), p.variances(), p.total_variance());
  EXPECT_EQ(q.components(), p.components());
}

}  // namespace
}  // namespace vox::face
