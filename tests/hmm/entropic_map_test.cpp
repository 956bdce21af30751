// Entropic MAP (algorithms.md §1.2-1.6): the 18 verified test vectors of §1.6, maximality and
// stationarity on random rows, input validation and extreme evidence.
#include "hmm/entropic_map.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"

namespace vox::hmm {
namespace {

// Log posterior F(theta) = sum (omega_i + Z theta_i) log theta_i (§1.1); -inf off the support.
double Objective(const Eigen::VectorXd& omega, const Eigen::VectorXd& theta, double z) {
  double f = 0.0;
  for (Eigen::Index i = 0; i < omega.size(); ++i) {
    if (theta(i) > 0) f += (omega(i) + z * theta(i)) * std::log(theta(i));
    else if (omega(i) > 0) return -INFINITY;
  }
  return f;
}

struct Vector16 {
  std::vector<double> omega;
  double z;
  std::vector<double> theta;
  double lambda;
  int w0_cell;  // -1: all W_{-1} (or Z <= 0)
};

// §1.6, verbatim (12 significant digits as printed by verify/entropic.py).
const std::vector<Vector16>& Table() {
  static const std::vector<Vector16> t = {
      {{1, 2}, 1, {0.267547515606, 0.732452484394}, -3.41919574343, -1},
      {{10, 5}, 1, {0.677478217988, 0.322521782012}, -15.3712442866, -1},
      {{5, 3, 1}, -1, {0.535439706363, 0.337920015374, 0.126640278263}, -8.96278655758, -1},
      {{5, 3, 1}, 0, {5.0 / 9, 3.0 / 9, 1.0 / 9}, -9, -1},
      {{5, 3, 1}, 0.5, {0.566712946744, 0.32991244746, 0.103374605796}, -9.03885766147, -1},
      {{5, 3, 1}, 1, {0.578674394889, 0.325530695219, 0.0957949098922}, -9.09342228313, -1},
      {{5, 3, 1}, 2, {0.605292221834, 0.313213736848, 0.0814940413179}, -9.25638505565, -1},
      {{5, 3, 1}, 5, {0.709899842524, 0.241105250797, 0.0489949066787}, -10.3300901611, -1},
      {{5, 3, 1}, 9, {0.839683061947, 0.133173805722, 0.0271431323307}, -13.3820507864, 0},
      {{5, 3, 1}, 20, {0.944015668754, 0.0454890426879, 0.0104952885583}, -24.1442719621, 0},
      {{3, 1}, 0.5, {0.777037540063, 0.222962459937}, -4.23468402122, -1},
      {{3, 1}, 2, {0.859375399037, 0.140624600963}, -5.18780860238, -1},
      {{0.5, 0.1}, 1, {0.97638112519, 0.0236188748099}, -1.48819283863, 0},
      {{0.3, 0.3}, 1, {0.862782185242, 0.137217814758}, -1.20011931317, 0},
      {{0.9, 0.5, 0.05}, 1, {0.792758492893, 0.198354526155, 0.00888698095257}, -1.90303973764, -1},
      {{4, 2, 1, 0.5, 0.1, 0}, 1,
       {0.567445945937, 0.254781304902, 0.115757068476, 0.0530880008506, 0.00892767983502, 0},
       -7.48251979189, -1},
      {{100, 60, 30, 5, 1, 0.2}, 1,
       {0.510846045941, 0.305705787571, 0.152312230176, 0.0251553734671, 0.00499046241292,
        0.000990100431002},
       -196.082005893, -1},
      {{20, 1e-3, 1e-300}, 1, {0.999967018683, 3.29813171726e-05, 1.39401631161e-303},
       -21.0006266662, -1},
  };
  return t;
}

Eigen::VectorXd Vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
}

class EntropicMapVector : public ::testing::TestWithParam<int> {};

TEST_P(EntropicMapVector, MatchesAlgorithmsTable) {
  const Vector16& v = Table()[GetParam()];
  const EntropicMapResult r = EntropicMap(Vec(v.omega), v.z);
  ASSERT_EQ(r.theta.size(), Eigen::Index(v.theta.size()));
  for (size_t i = 0; i < v.theta.size(); ++i) {
    // 1e-9 absolute, and relative for the tiny cells (1.39e-303) whose absolute error is moot.
    EXPECT_NEAR(r.theta(i), v.theta[i], 1e-9 * std::max(1e-3, v.theta[i])) << "cell " << i;
    if (v.omega[i] == 0 && v.z > 0) {
      EXPECT_EQ(r.theta(i), 0.0);
    }
  }
  EXPECT_NEAR(r.lambda, v.lambda, 1e-9 * std::max(1.0, std::fabs(v.lambda)));
  EXPECT_EQ(r.w0_cell, v.w0_cell);
  EXPECT_NEAR(r.theta.sum(), 1.0, 1e-15);
  EXPECT_LE(r.residual, 1e-11);
}

INSTANTIATE_TEST_SUITE_P(Section16, EntropicMapVector, ::testing::Range(0, 18));

TEST(EntropicMap, SymmetricTieReturnsOneOfTheMirrors) {
  const EntropicMapResult a = EntropicMap(Vec({0.3, 0.3}), 1.0);
  // Deterministic tie-break: lowest index takes W_0 and the larger share (§1.3).
  EXPECT_EQ(a.w0_cell, 0);
  EXPECT_GT(a.theta(0), a.theta(1));
  const Eigen::VectorXd mirror = Vec({0.137217814758, 0.862782185242});
  EXPECT_NEAR(Objective(Vec({0.3, 0.3}), a.theta, 1.0),
              Objective(Vec({0.3, 0.3}), mirror, 1.0), 1e-10);
  EXPECT_EQ(EntropicMap(Vec({0.3, 0.3}), 1.0).theta, a.theta);  // repeatable
}

TEST(EntropicMap, MaximumLikelihoodAtZeroZ) {
  const EntropicMapResult r = EntropicMap(Vec({2, 0, 6}), 0.0);
  EXPECT_DOUBLE_EQ(r.theta(0), 0.25);
  EXPECT_EQ(r.theta(1), 0.0);
  EXPECT_DOUBLE_EQ(r.lambda, -8.0);
  EXPECT_EQ(r.iterations, 0);
}

TEST(EntropicMap, ZeroEvidenceCellsUnderNegativeZ) {
  // Z < 0 (maximum-entropy side): an empty cell is alive with theta = exp(-1 - lambda/Z) (§1.5).
  const double z = -1.5;
  const EntropicMapResult r = EntropicMap(Vec({4, 0, 1}), z);
  EXPECT_GT(r.theta(1), 0.0);
  EXPECT_NEAR(r.theta(1), std::exp(-1.0 - r.lambda / z), 1e-14);
  EXPECT_LE(r.residual, 1e-12);
  EXPECT_EQ(r.w0_cell, -1);
}

TEST(EntropicMap, SingleLiveCellIsOneHot) {
  const EntropicMapResult r = EntropicMap(Vec({0, 3, 0}), 1.0);
  EXPECT_EQ(r.theta, Vec({0, 1, 0}));
  EXPECT_DOUBLE_EQ(r.lambda, -4.0);  // eq. (1) with theta = 1
  EXPECT_EQ(r.w0_cell, -1);
  EXPECT_EQ(EntropicMap(Vec({0, 0.5}), 1.0).w0_cell, 1);  // w = -omega/Z = -0.5 is on W_0
}

// Random rows of weak and strong evidence (zeros included): the estimate is a maximum of F
// on the simplex, against random points and against small feasible perturbations.
TEST(EntropicMap, IsMaximumOnRandomRows) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::gamma_distribution<double> gamma(1.0);
  int w0_rows = 0;
  for (double z : {0.5, 1.0, 2.0, 5.0, -1.0}) {  // Z < 0 too: strictly concave, §1.3
    for (int trial = 0; trial < 60; ++trial) {
      const int k = 2 + trial % 7;
      const double scale = std::pow(10.0, -2.0 + 4.0 * unit(rng));  // weak to strong evidence
      Eigen::VectorXd omega(k);
      for (int i = 0; i < k; ++i) omega(i) = unit(rng) < 0.15 ? 0.0 : scale * unit(rng);
      if (omega.sum() == 0) omega(0) = scale;
      const EntropicMapResult r = EntropicMap(omega, z);
      w0_rows += r.w0_cell >= 0;
      SCOPED_TRACE(::testing::Message() << "z=" << z << " omega=" << omega.transpose());
      ASSERT_TRUE(r.theta.allFinite());
      EXPECT_NEAR(r.theta.sum(), 1.0, 1e-14);
      EXPECT_LE(r.residual, 1e-9);
      const double best = Objective(omega, r.theta, z);
      for (int s = 0; s < 200; ++s) {
        Eigen::VectorXd p(k);
        for (int i = 0; i < k; ++i) p(i) = omega(i) > 0 ? gamma(rng) : 0.0;
        p /= p.sum();
        ASSERT_GE(best, Objective(omega, p, z) - 1e-12) << "random point " << p.transpose();
        // Small move towards p stays feasible and must not increase F.
        const Eigen::VectorXd q = (1 - 1e-4) * r.theta + 1e-4 * p;
        ASSERT_GE(best, Objective(omega, q, z) - 1e-12) << "perturbation";
      }
    }
  }
  EXPECT_GT(w0_rows, 10);  // the W_0 branch was exercised
}

TEST(EntropicMap, RejectsInvalidEvidence) {
  EXPECT_THROW(EntropicMap(Eigen::VectorXd(), 1.0), Error);
  EXPECT_THROW(EntropicMap(Vec({1, -0.5}), 1.0), Error);
  EXPECT_THROW(EntropicMap(Vec({1, NAN}), 1.0), Error);
  EXPECT_THROW(EntropicMap(Vec({1, INFINITY}), 1.0), Error);
  EXPECT_THROW(EntropicMap(Vec({0, 0, 0}), 1.0), Error);
  EXPECT_THROW(EntropicMap(Vec({1, 2}), NAN), Error);
  EXPECT_THROW(EntropicMap(Vec({1, 2}), 1e307), Error);
}

TEST(EntropicMap, ExtremeEvidenceNeverNaN) {
  const std::vector<std::vector<double>> rows = {
      {1e-300, 3e-301, 0}, {1e300, 1e300, 1e-300}, {1e300, 1, 0}, {1e-320, 1}, {7, 7, 7, 7}};
  for (const auto& row : rows) {
    for (double z : {-1e300, -1e3, -1.0, -1e-10, 0.0, 1e-10, 1.0, 1e3, 1e100, 1e300}) {
      const Eigen::VectorXd omega = Vec(row);
      const EntropicMapResult r = EntropicMap(omega, z);
      SCOPED_TRACE(::testing::Message() << "z=" << z << " omega=" << omega.transpose());
      ASSERT_TRUE(r.theta.allFinite());
      ASSERT_TRUE(std::isfinite(r.lambda));
      EXPECT_TRUE((r.theta.array() >= 0).all());
      EXPECT_NEAR(r.theta.sum(), 1.0, 1e-14);
      // Stationarity relative to the size of the terms in eq. (1).
      EXPECT_LE(r.residual, 1e-9 * (std::fabs(r.lambda) + std::fabs(z) + 1.0));
    }
  }
}

}  // namespace
}  // namespace vox::hmm
