// Bad input to training and evaluation: a clear vox::Error, or the documented handling.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.h"
#include "hmm/baum_welch.h"
#include "hmm/hmm_diagnostics.h"
#include "hmm_test_util.h"

namespace vox::hmm {
namespace {

std::vector<Eigen::MatrixXd> Data() {
  return {SampleHmm(testing::SeparatedHmm(), 120, 5).observations};
}

TrainOptions Small() {
  TrainOptions o;
  o.states = 3;
  o.max_iterations = 5;
  return o;
}

TEST(HmmBadInput, NanOrInfInDataIsAnError) {
  auto data = Data();
  data[0](17, 1) = std::nan("");
  EXPECT_THROW(TrainHmm(data, Small()), vox::Error);
  data[0](17, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(TrainHmm(data, Small()), vox::Error);
  EXPECT_THROW(DiagnoseHmm(testing::SeparatedHmm(), data), vox::Error);
}

TEST(HmmBadInput, FewerFramesThanStatesIsAnError) {
  TrainOptions o = Small();
  o.states = 10;
  const std::vector<Eigen::MatrixXd> data = {Eigen::MatrixXd::Random(6, 2)};
  EXPECT_THROW(TrainHmm(data, o), vox::Error);
}

TEST(HmmBadInput, EmptySequenceOrNoSequencesIsAnError) {
  auto data = Data();
  data.push_back(Eigen::MatrixXd(0, 2));
  EXPECT_THROW(TrainHmm(data, Small()), vox::Error);
  EXPECT_THROW(TrainHmm({}, Small()), vox::Error);
  data.pop_back();
  data.push_back(Eigen::MatrixXd::Zero(10, 3));  // wrong dimension count
  EXPECT_THROW(TrainHmm(data, Small()), vox::Error);
}

TEST(HmmBadInput, ZeroVarianceDimensionIsHandledByTheVarianceFloor) {
  auto data = Data();
  data[0].col(1).setConstant(3.0);  // dimension 1 never varies
  for (Estimator e : {Estimator::kEntropic, Estimator::kMaximumLikelihood}) {
    TrainOptions o = Small();
    o.estimator = e;
    const TrainResult r = TrainHmm(data, o);
    for (const Gaussian& g : r.model.outputs) {
      EXPECT_TRUE(g.covariance.allFinite());
      EXPECT_GE(g.covariance(1, 1), r.report.variance_floor_absolute * (1 - 1e-9));
    }
    for (const IterationRecord& rec : r.report.history) EXPECT_TRUE(std::isfinite(rec.log_posterior));
  }
}

TEST(HmmBadInput, SingularCovarianceInAGivenModelIsAnError) {
  GaussianHmm m = testing::SeparatedHmm();
  m.outputs[1].covariance << 1.0, 1.0, 1.0, 1.0;  // rank 1
  EXPECT_THROW(m.Validate(), vox::Error);
  EXPECT_THROW(DiagnoseHmm(m, Data()), vox::Error);
  EXPECT_THROW(TrainHmmFrom(m, Data(), Small()), vox::Error);
}

TEST(HmmBadInput, InvalidModelAndOptionsAreErrors) {
  GaussianHmm m = testing::SeparatedHmm();
  m.transition(0, 0) = 0.5;  // row no longer sums to 1
  EXPECT_THROW(m.Validate(), vox::Error);
  TrainOptions o = Small();
  o.variance_floor = 0;
  EXPECT_THROW(o.Validate(), vox::Error);
  o = Small();
  o.z = {1.0, 0.5, 10};  // annealing must raise Z
  EXPECT_THROW(o.Validate(), vox::Error);
  EXPECT_THROW(ParseEstimator("bayes"), vox::Error);
  EXPECT_EQ(ParseEstimator("ml"), Estimator::kMaximumLikelihood);
}

TEST(HmmBadInput, IdenticalFramesStillTrainToAFiniteModel) {
  // Every frame equal: no variance anywhere; the floor keeps every covariance usable.
  const std::vector<Eigen::MatrixXd> data = {Eigen::MatrixXd::Constant(50, 2, 1.5)};
  const TrainResult r = TrainHmm(data, Small());
  for (const Gaussian& g : r.model.outputs) EXPECT_TRUE(g.covariance.allFinite());
  EXPECT_TRUE(std::isfinite(r.report.history.back().log_likelihood));
}

}  // namespace
}  // namespace vox::hmm
