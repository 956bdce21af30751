// State trimming (algorithms.md §1.8): only posterior-raising deletions, verified independently.
#include <gtest/gtest.h>

#include "hmm/reestimation.h"
#include "hmm/state_trimming.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

std::vector<Eigen::MatrixXd> Data() {
  std::vector<Eigen::MatrixXd> data;
  for (int s = 0; s < 2; ++s)
    data.push_back(SampleHmm(testing::SeparatedHmm(), 200, 1000 + s).observations);
  return data;
}

double Posterior(const GaussianHmm& m, const std::vector<Eigen::MatrixXd>& data) {
  ForwardBackwardScratch scratch;
  return TotalLogLikelihood(m, EmissionLogLikelihoods(m, data), scratch) + LogPrior(m, 1.0, true);
}

TEST(StateTrimming, RemovesADuplicatedStateAndRaisesThePosterior) {
  const auto data = Data();
  GaussianHmm m = testing::SeparatedHmm();
  m.outputs.push_back(m.outputs[0]);  // state 3 duplicates state 0
  m.initial = Eigen::VectorXd::Constant(4, 0.25);
  m.transition.resize(4, 4);
  m.transition << 0.9, 0.04, 0.02, 0.04, 0.05, 0.9, 0.05, 0, 0.1, 0.05, 0.85, 0, 0.45, 0.04,
      0.01, 0.5;
  const double before = Posterior(m, data);
  auto log_b = EmissionLogLikelihoods(m, data);
  ForwardBackwardScratch scratch;
  EStepStats stats;
  RunEStep(m, log_b, stats, scratch);
  const StateTrimResult r = TrimStates(m, log_b, stats.occupancy, {}, scratch);
  EXPECT_EQ(r.trimmed, 1);
  EXPECT_EQ(r.unused_removed, 0);
  ASSERT_EQ(m.States(), 3);
  EXPECT_NEAR(r.log_posterior_before, before, 1e-8);
  EXPECT_NEAR(r.log_posterior_after, Posterior(m, data), 1e-8);  // recomputed from scratch
  EXPECT_GT(r.log_posterior_after, before);
  // The cached emission columns follow the survivors.
  EXPECT_EQ(log_b[0], EmissionLogLikelihoods(m, data)[0]);
  // Survivors keep their order: the true states 0, 1, 2 remain (one of the two copies of 0).
  EXPECT_NEAR(m.outputs[1].mean(0), 10.0, 1e-12);
  EXPECT_NEAR(m.outputs[2].mean(1), 10.0, 1e-12);
}

TEST(StateTrimming, RemovesUnusedStatesOutrightAndKeepsNeededOnes) {
  const auto data = Data();
  GaussianHmm m = testing::SeparatedHmm();
  auto log_b = EmissionLogLikelihoods(m, data);
  ForwardBackwardScratch scratch;
  EStepStats stats;
  RunEStep(m, log_b, stats, scratch);
  // The true model: every state is needed, nothing is removed.
  GaussianHmm same = m;
  auto same_b = log_b;
  const StateTrimResult keep = TrimStates(same, same_b, stats.occupancy, {}, scratch);
  EXPECT_EQ(keep.trimmed + keep.unused_removed, 0);
  EXPECT_EQ(same.States(), 3);
  // Declare state 2 unused (occupancy 0): removed without the posterior test.
  Eigen::VectorXd occ = stats.occupancy;
  occ(2) = 0;
  const StateTrimResult r = TrimStates(m, log_b, occ, {}, scratch);
  EXPECT_EQ(r.unused_removed, 1);
  EXPECT_EQ(m.States(), 2);
  EXPECT_NEAR(m.transition.row(0).sum(), 1.0, 1e-15);
  EXPECT_NEAR(m.initial.sum(), 1.0, 1e-15);
}

}  // namespace
}  // namespace vox::hmm
