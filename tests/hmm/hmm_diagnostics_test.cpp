// Model + data diagnostics (algorithms.md §4): brute-force checks on tiny cases and the
// Markov-chain fields.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "hmm/hmm_diagnostics.h"
#include "hmm/viterbi.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

TEST(HmmDiagnostics, MatchesBruteForceOnTinySequences) {
  const GaussianHmm m = testing::RandomHmm(3, 2, 41);
  const std::vector<Eigen::MatrixXd> data = {SampleHmm(m, 5, 1).observations,
                                             SampleHmm(m, 4, 2).observations};
  const HmmDiagnostics d = DiagnoseHmm(m, data, 1.0);
  double ll = 0, h = 0, best = 0;
  for (const auto& x : data) {
    const testing::BruteForce bf =
        testing::Enumerate(m.initial, m.transition, EmissionModel(m).LogLikelihoods(x));
    ll += bf.log_likelihood;
    h += bf.conditional_entropy;
    best += bf.best_log_probability;
  }
  EXPECT_EQ(d.frames, 9);
  EXPECT_NEAR(d.log_likelihood, ll, 1e-10);
  EXPECT_NEAR(d.conditional_entropy_nats, h, 1e-11);
  EXPECT_NEAR(d.entropy_rate_nats, h / 9, 1e-12);
  EXPECT_NEAR(d.entropy_rate_bits, h / 9 / std::numbers::ln2, 1e-12);
  EXPECT_NEAR(d.viterbi_log_probability, best, 1e-10);
  EXPECT_NEAR(d.viterbi_posterior_mass, std::exp(best - ll), 1e-12);
  EXPECT_GE(d.occupancy_entropy_rate_nats, d.entropy_rate_nats - 1e-12);
  // The entropic prior at Z = 1, computed here from its definition (algorithms.md §1.11):
  // -Z [H(pi) + sum_j H(a_j.) + sum_i 1/2 log |2 pi e K_i|], entropies in nats.
  auto entropy = [](const Eigen::VectorXd& p) {
    double h = 0;
    for (double v : p) h -= v > 0 ? v * std::log(v) : 0.0;
    return h;
  };
  double prior_entropy = entropy(m.initial);
  for (int j = 0; j < m.States(); ++j) prior_entropy += entropy(m.transition.row(j).transpose());
  for (const Gaussian& g : m.outputs)
    prior_entropy += 0.5 * std::log(Eigen::MatrixXd(2 * std::numbers::pi * std::numbers::e * g.covariance).determinant());
  EXPECT_NEAR(d.log_posterior, ll - 1.0 * prior_entropy, 1e-9);
  EXPECT_EQ(DiagnoseHmm(m, data, 0.0).log_posterior, d.log_likelihood);
}

TEST(HmmDiagnostics, MarkovFieldsFollowTheTransitionMatrix) {
  GaussianHmm m = testing::RandomHmm(3, 2, 42);
  m.transition << 0.8, 0.15, 0.05, 0.1, 0.7, 0.2, 0.25, 0.25, 0.5;  // §4.2 test matrix
  const HmmDiagnostics d = DiagnoseHmm(m, {SampleHmm(m, 50, 3).observations});
  EXPECT_NEAR(d.markov.entropy_rate_nats, 0.766595713038854, 1e-9);
  EXPECT_NEAR(d.markov.perplexity, 2.15242629044745, 1e-9);
  EXPECT_EQ(d.markov.states, 3);
  EXPECT_EQ(d.markov.transitions, 9);
}

TEST(HmmDiagnostics, UnambiguousDataGiveZeroEntropyAndFullViterbiMass) {
  GaussianHmm m = testing::SeparatedHmm();  // means 10 sd apart: the state is plain to see
  for (Gaussian& g : m.outputs) g.covariance *= 0.01;
  const HmmDiagnostics d = DiagnoseHmm(m, {SampleHmm(m, 200, 4).observations});
  EXPECT_LT(d.entropy_rate_nats, 1e-9);
  EXPECT_GT(d.viterbi_posterior_mass, 1 - 1e-9);
}

}  // namespace
}  // namespace vox::hmm
