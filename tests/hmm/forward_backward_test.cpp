// Forward-backward: scaled and log-space forms against brute-force enumeration over all state
// paths (T <= 6, N <= 3), against each other on longer sequences, and the §4.1 discrete vector.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.h"
#include "hmm/forward_backward.h"
#include "hmm/gaussian_hmm.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

using testing::Enumerate;

TEST(ForwardBackward, ScaledAndLogMatchBruteForceOnTinyGaussianHmms) {
  for (int n = 1; n <= 3; ++n)
    for (int t_len = 1; t_len <= 6; ++t_len) {
      const GaussianHmm m = testing::RandomHmm(n, 2, 100 + 10 * n + t_len);
      const HmmSample sample = SampleHmm(m, t_len, 7 + t_len);
      const Eigen::MatrixXd log_b = EmissionModel(m).LogLikelihoods(sample.observations);
      const testing::BruteForce bf = Enumerate(m.initial, m.transition, log_b);
      Posteriors scaled, logspace;
      ForwardBackwardScratch scratch;
      ASSERT_TRUE(ForwardBackwardScaled(m.initial, m.transition, log_b, scaled, scratch));
      ForwardBackwardLog(m.initial, m.transition, log_b, logspace);
      for (const Posteriors* p : {&scaled, &logspace}) {
        EXPECT_NEAR(p->log_likelihood, bf.log_likelihood, 1e-10) << "n=" << n << " T=" << t_len;
        EXPECT_LT((p->gamma - bf.gamma).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((p->xi_sum - bf.xi_sum).cwiseAbs().maxCoeff(), 1e-12);
      }
    }
}

TEST(ForwardBackward, ScaledAgreesWithLogSpaceOnLongSequence) {
  const GaussianHmm m = testing::RandomHmm(4, 3, 5);
  const Eigen::MatrixXd log_b = EmissionModel(m).LogLikelihoods(SampleHmm(m, 400, 9).observations);
  Posteriors scaled, logspace;
  ForwardBackwardScratch scratch;
  ASSERT_TRUE(ForwardBackwardScaled(m.initial, m.transition, log_b, scaled, scratch));
  ForwardBackwardLog(m.initial, m.transition, log_b, logspace);
  EXPECT_NEAR(scaled.log_likelihood, logspace.log_likelihood,
              1e-10 * std::abs(logspace.log_likelihood));
  EXPECT_LT((scaled.gamma - logspace.gamma).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((scaled.xi_sum - logspace.xi_sum).cwiseAbs().maxCoeff(), 1e-8);
  // Expected transition counts sum to T - 1; each gamma row to 1.
  EXPECT_NEAR(scaled.xi_sum.sum(), 399.0, 1e-9);
  EXPECT_LT((scaled.gamma.rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12);
}

TEST(ForwardBackward, DiscreteTextbookCaseOfSection41) {
  const testing::DiscreteCase c = testing::Section41Case();
  const Posteriors p = ForwardBackward(c.initial, c.transition, c.log_b);
  EXPECT_NEAR(p.log_likelihood, -7.95516494851231, 1e-12);  // algorithms.md §4.1 [V]
  EXPECT_NEAR(p.gamma(0, 0), 0.838896158574, 1e-11);         // verify/outputs.txt gamma[0]
  EXPECT_NEAR(p.gamma(0, 1), 0.0429623965537, 1e-11);
  EXPECT_NEAR(p.gamma(0, 2), 0.118141444872, 1e-11);
}

TEST(ForwardBackward, FallsBackToLogSpaceWhenScalingUnderflows) {
  // Only state 1 can start, and its density is e^-800 below state 0's: the scaled recursion's
  // first factor underflows to 0; the safe wrapper must still give the exact answer.
  const Eigen::Vector2d initial(0.0, 1.0);
  Eigen::Matrix2d a;
  a << 0.5, 0.5, 0.3, 0.7;
  Eigen::MatrixXd log_b(3, 2);
  log_b << 0.0, -800.0, -1.0, -2.0, -0.5, -3.0;
  Posteriors scaled;
  ForwardBackwardScratch scratch;
  EXPECT_FALSE(ForwardBackwardScaled(initial, a, log_b, scaled, scratch));
  Posteriors safe;
  ForwardBackward(initial, a, log_b, safe, scratch);
  const testing::BruteForce bf = Enumerate(initial, a, log_b);
  EXPECT_NEAR(safe.log_likelihood, bf.log_likelihood, 1e-10);
  EXPECT_LT((safe.gamma - bf.gamma).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(ForwardLogLikelihood(initial, a, log_b, scratch), bf.log_likelihood, 1e-10);
}

TEST(ForwardBackward, ImpossibleSequenceIsAClearError) {
  const Eigen::Vector2d initial(1.0, 0.0);
  const Eigen::Matrix2d a = Eigen::Matrix2d::Identity();  // stuck in state 0
  Eigen::MatrixXd log_b(2, 2);
  log_b << 0.0, 0.0, -std::numeric_limits<double>::infinity(), 0.0;  // state 0 cannot emit x_1
  EXPECT_THROW(ForwardBackward(initial, a, log_b), vox::Error);
  ForwardBackwardScratch scratch;
  EXPECT_EQ(ForwardLogLikelihood(initial, a, log_b, scratch),
            -std::numeric_limits<double>::infinity());
}

TEST(ForwardBackward, RejectsMalformedInputs) {
  const Eigen::Vector2d initial(0.5, 0.5);
  const Eigen::Matrix2d a = Eigen::Matrix2d::Constant(0.5);
  EXPECT_THROW(ForwardBackward(initial, a, Eigen::MatrixXd(0, 2)), vox::Error);  // empty
  EXPECT_THROW(ForwardBackward(initial, a, Eigen::MatrixXd::Zero(3, 3)), vox::Error);
  Eigen::MatrixXd nan_b = Eigen::MatrixXd::Zero(3, 2);
  nan_b(1, 1) = std::nan("");
  EXPECT_THROW(ForwardBackward(initial, a, nan_b), vox::Error);
}

}  // namespace
}  // namespace vox::hmm
