// Viterbi = brute-force argmax over all state paths; its log probability is the path's.
#include <gtest/gtest.h>

#include "core/error.h"
#include "hmm/gaussian_hmm.h"
#include "hmm/viterbi.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

TEST(Viterbi, EqualsBruteForceArgmaxOnTinyHmms) {
  for (int n = 1; n <= 3; ++n)
    for (int t_len = 1; t_len <= 6; ++t_len) {
      const GaussianHmm m = testing::RandomHmm(n, 2, 300 + 10 * n + t_len);
      const Eigen::MatrixXd log_b =
          EmissionModel(m).LogLikelihoods(SampleHmm(m, t_len, 11 + t_len).observations);
      const testing::BruteForce bf = testing::Enumerate(m.initial, m.transition, log_b);
      const ViterbiPath v = Viterbi(m.initial, m.transition, log_b);
      EXPECT_EQ(v.states, bf.best_path) << "n=" << n << " T=" << t_len;
      EXPECT_NEAR(v.log_probability, bf.best_log_probability, 1e-10);
      EXPECT_NEAR(PathLogProbability(m.initial, m.transition, log_b, v.states), v.log_probability,
                  1e-10);
    }
}

TEST(Viterbi, DiscreteCaseAndExtinctTransitions) {
  testing::DiscreteCase c = testing::Section41Case();
  const testing::BruteForce bf = testing::Enumerate(c.initial, c.transition, c.log_b);
  EXPECT_EQ(Viterbi(c.initial, c.transition, c.log_b).states, bf.best_path);
  // Extinguish 0 -> 0: the decoder must never use it (log 0 = -inf, not NaN).
  c.transition.row(0) << 0.0, 0.75, 0.25;
  const ViterbiPath v = Viterbi(c.initial, c.transition, c.log_b);
  for (size_t t = 1; t < v.states.size(); ++t)
    EXPECT_FALSE(v.states[t - 1] == 0 && v.states[t] == 0);
  EXPECT_TRUE(std::isfinite(v.log_probability));
}

TEST(Viterbi, ImpossibleSequenceThrows) {
  const Eigen::Vector2d initial(1.0, 0.0);
  const Eigen::Matrix2d a = Eigen::Matrix2d::Identity();
  Eigen::MatrixXd log_b(2, 2);
  log_b << 0.0, 0.0, -INFINITY, 0.0;
  EXPECT_THROW(Viterbi(initial, a, log_b), vox::Error);
}

}  // namespace
}  // namespace vox::hmm
