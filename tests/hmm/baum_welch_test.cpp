// Training properties (algorithms.md §1.11): monotone log-posterior at fixed Z for ML and
// entropic EM, posterior-raising trims, recovery of a sampled model, determinism.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "hmm/baum_welch.h"
#include "hmm/kmeans_init.h"
#include "hmm/reestimation.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

std::vector<Eigen::MatrixXd> SampledData(const GaussianHmm& m, int sequences, int frames) {
  std::vector<Eigen::MatrixXd> data;
  for (int s = 0; s < sequences; ++s) data.push_back(SampleHmm(m, frames, 1000 + s).observations);
  return data;
}

void ExpectNonDecreasing(const TrainingReport& r) {
  for (size_t k = 1; k < r.history.size(); ++k) {
    const IterationRecord& a = r.history[k - 1];
    const IterationRecord& b = r.history[k];
    if (a.z != b.z) continue;  // the objective changes while Z anneals
    EXPECT_GE(b.log_posterior, a.log_posterior - 1e-9 * std::abs(a.log_posterior))
        << "iteration " << b.iteration << " z=" << b.z;
  }
}

TEST(BaumWelch, MaximumLikelihoodNeverDecreasesTheLikelihood) {
  const auto data = SampledData(testing::RandomHmm(3, 2, 21), 2, 150);
  TrainOptions o;
  o.states = 4;  // over-complete on purpose: EM must still be monotone
  o.estimator = Estimator::kMaximumLikelihood;
  o.max_iterations = 30;
  o.tolerance = 0;
  const TrainResult r = TrainHmm(data, o);
  ASSERT_EQ(r.report.history.size(), 31u);
  for (const IterationRecord& rec : r.report.history) {
    EXPECT_EQ(rec.z, 0.0);
    EXPECT_EQ(rec.log_posterior, rec.log_likelihood);
  }
  ExpectNonDecreasing(r.report);
}

TEST(BaumWelch, EntropicAtFixedZNeverDecreasesThePosterior) {
  const auto data = SampledData(testing::RandomHmm(3, 2, 22), 2, 150);
  TrainOptions o;
  o.states = 5;
  o.z = {1.0, 1.0, 0};  // Z = 1 from the start
  o.trimming = false;
  o.max_iterations = 30;
  o.tolerance = 0;
  const TrainResult r = TrainHmm(data, o);
  ExpectNonDecreasing(r.report);
  // The entropic prior buys structure: lower transition entropy than ML from the same start.
  TrainOptions ml = o;
  ml.estimator = Estimator::kMaximumLikelihood;
  const TrainResult m = TrainHmm(data, ml);
  EXPECT_GT(LogPrior(r.model, 1.0, false), LogPrior(m.model, 1.0, false));  // -sum of row entropies
}

// The generating 3-state model plus exact copies of states 0 and 1 that are entered rarely
// (2%): the copies are redundant, so state trimming must remove them, and only through
// posterior-raising deletions.
GaussianHmm WithDuplicates() {
  const GaussianHmm t = testing::SeparatedHmm();
  GaussianHmm m;
  m.initial.resize(5);
  m.initial << 0.48, 0.28, 0.2, 0.02, 0.02;
  m.transition = Eigen::MatrixXd::Constant(5, 5, 0.02);
  m.transition.topLeftCorner(3, 3) = 0.96 * t.transition;
  m.transition.row(3) = m.transition.row(0);
  m.transition.row(4) = m.transition.row(1);
  m.outputs = t.outputs;
  m.outputs.push_back(t.outputs[0]);
  m.outputs.push_back(t.outputs[1]);
  return m;
}

TEST(BaumWelch, TrimmingOnlyAcceptsPosteriorRaisingDeletions) {
  const auto data = SampledData(testing::SeparatedHmm(), 2, 200);
  TrainOptions o;
  o.z = {1.0, 1.0, 0};
  o.trim_interval = 1;
  o.max_iterations = 20;
  const TrainResult r = TrainHmmFrom(WithDuplicates(), data, o);
  int state_trims = 0, parameter_trims = 0;
  for (const IterationRecord& rec : r.report.history) {
    if (rec.states_trimmed + rec.parameters_trimmed > 0 && rec.states_unused_removed == 0) {
      EXPECT_GT(rec.log_posterior, rec.log_posterior_before_trim) << "iteration " << rec.iteration;
    }
    EXPECT_GE(rec.log_posterior, rec.log_posterior_before_trim);
    state_trims += rec.states_trimmed;
    parameter_trims += rec.parameters_trimmed;
  }
  EXPECT_EQ(state_trims, 2);
  EXPECT_GT(parameter_trims, 0);
  EXPECT_EQ(r.model.States(), 3);
  ExpectNonDecreasing(r.report);
  // With annealing from Z = 0 and a k-means start the loop also stays monotone at every fixed Z.
  TrainOptions a;
  a.states = 6;
  a.z = {0.0, 1.0, 4};
  a.trim_interval = 2;
  a.max_iterations = 20;
  ExpectNonDecreasing(TrainHmm(data, a).report);
}

TEST(BaumWelch, RecoversAWellSeparatedSampledModel) {
  const GaussianHmm truth = testing::SeparatedHmm();
  const auto data = SampledData(truth, 4, 1500);
  TrainOptions o;
  o.states = 3;
  o.estimator = Estimator::kMaximumLikelihood;
  o.max_iterations = 50;
  const TrainResult r = TrainHmm(data, o);
  ASSERT_EQ(r.model.States(), 3);
  // Match learned states to true ones by nearest mean (the order is arbitrary).
  std::vector<int> map(3);
  for (int i = 0; i < 3; ++i) {
    double best = INFINITY;
    for (int j = 0; j < 3; ++j) {
      const double d = (r.model.outputs[j].mean - truth.outputs[i].mean).norm();
      if (d < best) best = d, map[i] = j;
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((r.model.outputs[map[i]].mean - truth.outputs[i].mean).norm(), 0.1);
    const Eigen::MatrixXd& k = r.model.outputs[map[i]].covariance;
    EXPECT_LT((k - truth.outputs[i].covariance).norm() / truth.outputs[i].covariance.norm(), 0.06);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(r.model.transition(map[i], map[j]), truth.transition(i, j), 0.02)
          << i << "->" << j;
  }
}

TEST(BaumWelch, SameSeedGivesIdenticalModelAndBothEstimatorsStartIdentical) {
  const auto data = SampledData(testing::RandomHmm(3, 3, 23), 1, 200);
  TrainOptions o;
  o.states = 4;
  o.max_iterations = 8;
  o.seed = 77;
  const TrainResult a = TrainHmm(data, o), b = TrainHmm(data, o);
  EXPECT_EQ(a.model.transition, b.model.transition);
  EXPECT_EQ(a.model.initial, b.model.initial);
  for (int i = 0; i < a.model.States(); ++i) {
    EXPECT_EQ(a.model.outputs[i].mean, b.model.outputs[i].mean);
    EXPECT_EQ(a.model.outputs[i].covariance, b.model.outputs[i].covariance);
  }
  TrainOptions ml = o;
  ml.estimator = Estimator::kMaximumLikelihood;
  const TrainResult c = TrainHmm(data, ml);
  // Iteration 0 evaluates the shared initial model; z_start = 0 makes even the posterior equal.
  EXPECT_EQ(a.report.history[0].log_likelihood, c.report.history[0].log_likelihood);
  TrainOptions other = o;
  other.seed = 78;
  EXPECT_NE(TrainHmm(data, other).report.history[0].log_likelihood,
            a.report.history[0].log_likelihood);
}

TEST(BaumWelch, ProgressCallbackSeesEveryIteration) {
  const auto data = SampledData(testing::SeparatedHmm(), 1, 200);
  TrainOptions o;
  o.states = 3;
  o.max_iterations = 6;
  o.tolerance = 0;
  std::vector<int> seen;
  const TrainResult r =
      TrainHmm(data, o, [&](const IterationRecord& rec) { seen.push_back(rec.iteration); });
  ASSERT_EQ(seen.size(), r.report.history.size());
  for (size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], static_cast<int>(k));
  EXPECT_NEAR(r.report.history[3].z, 3.0 / 20.0, 1e-15);  // default linear schedule 0 -> 1 in 20
}

}  // namespace
}  // namespace vox::hmm
