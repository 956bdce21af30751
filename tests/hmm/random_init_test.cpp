// The random (conventional Baum-Welch) start, TrainOptions::initialisation = kRandom: seeded and
// deterministic, fully connected, means on distinct data frames, the global covariance; ML EM
// from it is monotone, never trims, and recovers a well-separated sampled model.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "hmm/baum_welch.h"
#include "hmm/gaussian.h"
#include "hmm/kmeans_init.h"
#include "hmm/random_init.h"
#include "hmm/reestimation.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

std::vector<Eigen::MatrixXd> SampledData(const GaussianHmm& m, int sequences, int frames) {
  std::vector<Eigen::MatrixXd> data;
  for (int s = 0; s < sequences; ++s) data.push_back(SampleHmm(m, frames, 2000 + s).observations);
  return data;
}

TrainOptions RandomStart(int states, unsigned long long seed) {
  TrainOptions o;
  o.states = states;
  o.estimator = Estimator::kMaximumLikelihood;
  o.initialisation = Initialisation::kRandom;
  o.seed = seed;
  return o;
}

double LogLikelihood(const GaussianHmm& m, const std::vector<Eigen::MatrixXd>& data) {
  ForwardBackwardScratch scratch;
  return TotalLogLikelihood(m, EmissionLogLikelihoods(m, data), scratch);
}

void ExpectIdentical(const GaussianHmm& a, const GaussianHmm& b) {
  EXPECT_EQ(a.initial, b.initial);
  EXPECT_EQ(a.transition, b.transition);
  ASSERT_EQ(a.outputs.size(), b.outputs.size());
  for (size_t i = 0; i < a.outputs.size(); ++i) {
    EXPECT_EQ(a.outputs[i].mean, b.outputs[i].mean);
    EXPECT_EQ(a.outputs[i].covariance, b.outputs[i].covariance);
  }
}

TEST(RandomInit, SameSeedGivesTheIdenticalModelAndOtherSeedsDiffer) {
  const auto data = SampledData(testing::RandomHmm(3, 2, 31), 2, 100);
  const GaussianHmm a = RandomInitialHmm(data, RandomStart(5, 7));
  ExpectIdentical(a, RandomInitialHmm(data, RandomStart(5, 7)));
  for (unsigned long long seed : {8ULL, 9ULL, 1000ULL}) {
    const GaussianHmm b = RandomInitialHmm(data, RandomStart(5, seed));
    EXPECT_NE(a.transition, b.transition) << seed;
    EXPECT_NE(a.initial, b.initial) << seed;
    bool means_differ = false;
    for (int i = 0; i < 5; ++i) means_differ = means_differ || a.outputs[i].mean != b.outputs[i].mean;
    EXPECT_TRUE(means_differ) << seed;
  }
  // InitialHmm (what TrainHmm starts from) dispatches on the option; k-means is another model.
  ExpectIdentical(a, InitialHmm(data, RandomStart(5, 7)));
  TrainOptions km = RandomStart(5, 7);
  km.initialisation = Initialisation::kKMeans;
  EXPECT_NE(InitialHmm(data, km).transition, a.transition);
}

TEST(RandomInit, StartIsFullyConnectedWithMeansOnDistinctFramesAndTheGlobalCovariance) {
  const auto data = SampledData(testing::RandomHmm(3, 2, 32), 2, 80);
  const TrainOptions o = RandomStart(6, 3);
  const GaussianHmm m = RandomInitialHmm(data, o);
  m.Validate();
  ASSERT_EQ(m.States(), 6);
  EXPECT_GT(m.initial.minCoeff(), 0.0);
  EXPECT_GT(m.transition.minCoeff(), 0.0);  // every one of the 36 transitions allowed
  EXPECT_EQ(CountTransitions(m), 36);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m.transition.row(i).sum(), 1.0, 1e-12);
  // Not near-uniform like the k-means start's jitter: Dirichlet(1) rows spread widely.
  EXPECT_GT(m.transition.maxCoeff() / m.transition.minCoeff(), 2.0);

  const Eigen::MatrixXd x = StackFrames(data);
  const Eigen::RowVectorXd mean = x.colwise().mean();
  const Eigen::MatrixXd c = x.rowwise() - mean;
  const Eigen::MatrixXd global = FloorCovariance(c.transpose() * c / static_cast<double>(x.rows()),
                                                 AbsoluteVarianceFloor(x, o.variance_floor));
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT((m.outputs[i].covariance - global).norm(), 1e-12 * global.norm()) << i;
    bool on_data = false;
    for (Eigen::Index t = 0; t < x.rows(); ++t) on_data = on_data || x.row(t).transpose() == m.outputs[i].mean;
    EXPECT_TRUE(on_data) << "state " << i << " mean is not a training frame";
    for (int j = 0; j < i; ++j) EXPECT_NE(m.outputs[i].mean, m.outputs[j].mean) << i << " " << j;
  }
}

TEST(RandomInit, DrawsDistinctFramesWhileTheDataHaveThem) {
  // 40 frames holding only 3 distinct values: 3 draws are the 3 values, a 4th must repeat one.
  Eigen::MatrixXd x(40, 2);
  for (int t = 0; t < 40; ++t) x.row(t) << t % 3, -(t % 3);
  std::mt19937_64 rng(5);
  std::vector<Eigen::Index> three = DrawDistinctFrames(x, 3, rng);
  std::vector<double> values;
  for (Eigen::Index t : three) values.push_back(x(t, 0));
  std::sort(values.begin(), values.end());
  EXPECT_EQ(values, (std::vector<double>{0, 1, 2}));
  const std::vector<Eigen::Index> four = DrawDistinctFrames(x, 4, rng);
  ASSERT_EQ(four.size(), 4u);
  std::vector<Eigen::Index> sorted = four;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());  // still no frame twice
  EXPECT_THROW(DrawDistinctFrames(x, 41, rng), vox::Error);
  // Constant data still gives a valid (if symmetric-in-the-means) start.
  const std::vector<Eigen::MatrixXd> flat = {Eigen::MatrixXd::Constant(10, 2, 4.0)};
  RandomInitialHmm(flat, RandomStart(3, 1)).Validate();
}

TEST(RandomInit, DirichletDrawsArePositiveAndUniformOnTheSimplex) {
  std::mt19937_64 rng(11);
  const int n = 4, draws = 20000;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n), sum_sq = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < draws; ++k) {
    const Eigen::VectorXd p = RandomDistribution(n, rng);
    ASSERT_GT(p.minCoeff(), 0.0);
    ASSERT_NEAR(p.sum(), 1.0, 1e-12);
    sum += p;
    sum_sq += p.cwiseProduct(p);
  }
  // Dirichlet(1,1,1,1): E p_i = 1/4, Var p_i = (n-1) / (n^2 (n+1)) = 3/80.
  for (int i = 0; i < n; ++i) {
    const double m = sum(i) / draws, v = sum_sq(i) / draws - m * m;
    EXPECT_NEAR(m, 0.25, 0.005) << i;
    EXPECT_NEAR(v, 3.0 / 80.0, 0.002) << i;
  }
}

TEST(RandomInit, MaximumLikelihoodFromItNeverDecreasesAndNeverTrims) {
  for (unsigned long long seed : {1ULL, 2ULL, 3ULL, 4ULL}) {
    const auto data = SampledData(testing::RandomHmm(3, 2, 40 + seed), 2, 150);
    TrainOptions o = RandomStart(5, seed);  // over-complete: EM must still be monotone
    o.max_iterations = 30;
    o.tolerance = 0;
    const TrainResult r = TrainHmm(data, o);
    ASSERT_EQ(r.report.history.size(), 31u);
    // Iteration 0 scores the random start itself, so TrainHmm really started from it.
    EXPECT_DOUBLE_EQ(r.report.history[0].log_likelihood,
                     LogLikelihood(RandomInitialHmm(data, o), data));
    for (size_t k = 0; k < r.report.history.size(); ++k) {
      const IterationRecord& rec = r.report.history[k];
      EXPECT_EQ(rec.z, 0.0);
      EXPECT_EQ(rec.states, 5);
      EXPECT_EQ(rec.parameters_trimmed + rec.states_trimmed + rec.states_unused_removed, 0);
      if (k > 0) {
        const double before = r.report.history[k - 1].log_likelihood;
        EXPECT_GE(rec.log_likelihood, before - 1e-9 * std::abs(before))
            << "seed " << seed << " iteration " << k;
      }
    }
    EXPECT_GT(r.report.history.back().log_likelihood, r.report.history[0].log_likelihood);
  }
}

// A random start can stall in a poorer local optimum (on this sample seeds 8 and 10 of 1..10
// leave two true states merged, 5 of 1..30 in all: the cost of not clustering first); seeds 1-3
// reach the global one, which is what this checks.
TEST(RandomInit, MaximumLikelihoodFromItRecoversAWellSeparatedSampledModel) {
  const GaussianHmm truth = testing::SeparatedHmm();
  const auto data = SampledData(truth, 4, 1500);
  const double truth_ll = LogLikelihood(truth, data);
  for (unsigned long long seed : {1ULL, 2ULL, 3ULL}) {
    TrainOptions o = RandomStart(3, seed);
    o.max_iterations = 100;
    const TrainResult r = TrainHmm(data, o);
    ASSERT_EQ(r.model.States(), 3);
    // ML reaches at least the generating model's likelihood on its own sample.
    EXPECT_GE(r.report.history.back().log_likelihood, truth_ll) << seed;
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
      EXPECT_LT((r.model.outputs[map[i]].mean - truth.outputs[i].mean).norm(), 0.1) << seed << " " << i;
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(r.model.transition(map[i], map[j]), truth.transition(i, j), 0.02)
            << seed << " " << i << "->" << j;
    }
  }
}

TEST(RandomInit, OptionsAcceptAndNameIt) {
  TrainOptions o = RandomStart(4, 1);
  EXPECT_NO_THROW(o.Validate());
  o.estimator = Estimator::kEntropic;  // an entropic run may start at random too
  EXPECT_NO_THROW(o.Validate());
  o.initialisation = static_cast<Initialisation>(7);
  EXPECT_THROW(o.Validate(), vox::Error);
  EXPECT_EQ(ParseInitialisation("random"), Initialisation::kRandom);
  EXPECT_EQ(ParseInitialisation("kmeans"), Initialisation::kKMeans);
  EXPECT_STREQ(InitialisationName(Initialisation::kRandom), "random");
  EXPECT_STREQ(InitialisationName(Initialisation::kKMeans), "kmeans");
  EXPECT_THROW(ParseInitialisation("uniform"), vox::Error);
  EXPECT_EQ(TrainOptions{}.initialisation, Initialisation::kKMeans);  // nothing else changes
}

TEST(RandomInit, BadDataIsAnError) {
  const std::vector<Eigen::MatrixXd> few = {Eigen::MatrixXd::Random(3, 2)};
  EXPECT_THROW(RandomInitialHmm(few, RandomStart(4, 1)), vox::Error);
  auto data = SampledData(testing::SeparatedHmm(), 1, 50);
  data[0](10, 0) = std::nan("");
  EXPECT_THROW(RandomInitialHmm(data, RandomStart(3, 1)), vox::Error);
  EXPECT_THROW(RandomInitialHmm({}, RandomStart(3, 1)), vox::Error);
}

}  // namespace
}  // namespace vox::hmm
