// H(S|X) by the Hernando et al. recursion (algorithms.md §4.1) against the [V] vector and
// brute-force enumeration on Gaussian HMMs.
#include <gtest/gtest.h>

#include "hmm/forward_backward.h"
#include "hmm/gaussian_hmm.h"
#include "hmm/sequence_entropy.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

TEST(SequenceEntropy, Section41DiscreteVector) {
  const testing::DiscreteCase c = testing::Section41Case();
  EXPECT_NEAR(ConditionalStateEntropy(c.initial, c.transition, c.log_b), 5.21674216412421, 1e-12);
  const Posteriors p = ForwardBackward(c.initial, c.transition, c.log_b);
  EXPECT_NEAR(OccupancyEntropy(p.gamma), 6.29396661843907, 1e-12);
}

TEST(SequenceEntropy, MatchesBruteForceOnGaussianHmms) {
  for (int n = 2; n <= 3; ++n)
    for (int t_len = 1; t_len <= 6; ++t_len) {
      const GaussianHmm m = testing::RandomHmm(n, 2, 500 + 10 * n + t_len);
      const Eigen::MatrixXd log_b =
          EmissionModel(m).LogLikelihoods(SampleHmm(m, t_len, 3 + t_len).observations);
      const testing::BruteForce bf = testing::Enumerate(m.initial, m.transition, log_b);
      const double h = ConditionalStateEntropy(m.initial, m.transition, log_b);
      EXPECT_NEAR(h, bf.conditional_entropy, 1e-12) << "n=" << n << " T=" << t_len;
      // Marginal occupancy entropy is an upper bound (§4.1).
      EXPECT_GE(OccupancyEntropy(ForwardBackward(m.initial, m.transition, log_b).gamma),
                h - 1e-12);
    }
}

TEST(SequenceEntropy, DeterministicChainHasZeroEntropy) {
  // A cycle 0 -> 1 -> 2 -> 0 started in state 0: the path is certain whatever the data.
  const Eigen::Vector3d initial(1, 0, 0);
  Eigen::Matrix3d a;
  a << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  const Eigen::MatrixXd log_b = Eigen::MatrixXd::Constant(5, 3, -1.0);
  EXPECT_NEAR(ConditionalStateEntropy(initial, a, log_b), 0.0, 1e-15);
}

}  // namespace
}  // namespace vox::hmm
