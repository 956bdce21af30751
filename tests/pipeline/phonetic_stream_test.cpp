// The phonetic stream at animate time (runtime/animate.h AnimateOptions::phonetic and
// ::phonetic_weight): a model whose phonetic dimensions are independent of its acoustic ones
// (block-diagonal covariances) has a known answer for every weight, and leaving the stream out is
// the exact marginal.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "features/phonetic_stream.h"
#include "hmm/gaussian.h"
#include "phonetic/phone_posteriors.h"
#include "pipeline/animate_test_util.h"
#include "runtime/animate.h"

namespace vox::pipeline {
namespace {

constexpr Eigen::Index kPhonetic = 15;

// TestModel() with a phonetic stream appended: per state a random mean and a diagonal covariance,
// uncorrelated with the acoustic features.
model::VoxfaceModel WithStream() {
  model::VoxfaceModel m = testing::TestModel();
  const Eigen::Index d = m.vocal.Dims();
  std::mt19937 rng(5);
  std::normal_distribution<double> z;
  std::uniform_real_distribution<double> var(0.5, 1.5);
  for (hmm::Gaussian& g : m.vocal.outputs) {
    Eigen::VectorXd mean(d + kPhonetic);
    mean.head(d) = g.mean;
    for (Eigen::Index k = 0; k < kPhonetic; ++k) mean(d + k) = z(rng) - 2.0;
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(d + kPhonetic, d + kPhonetic);
    cov.topLeftCorner(d, d) = g.covariance;
    for (Eigen::Index k = 0; k < kPhonetic; ++k) cov(d + k, d + k) = var(rng);
    g.mean = mean;
    g.covariance = cov;
  }
  const std::vector<std::string>& names = phonetic::ColumnNames();
  m.feature_columns.insert(m.feature_columns.end(), names.begin(), names.end());
  m.feature_config["phonetic"] = true;
  return m;
}

Eigen::MatrixXd LogB(const model::VoxfaceModel& m, const runtime::AnimateOptions& o, const Eigen::MatrixXd& x) {
  const runtime::Animator animator(m, o);
  runtime::AnimateScratch s;
  animator.Emissions(x, s);
  return s.log_b;
}

TEST(PhoneticStream, LeavingItOutIsTheExactMarginal) {
  const model::VoxfaceModel m = WithStream();
  const Eigen::Index d = testing::TestModel().vocal.Dims();
  EXPECT_EQ(phonetic::AcousticColumns(m.feature_columns), static_cast<std::size_t>(d));
  runtime::AnimateOptions off;
  off.phonetic = false;
  const model::VoxfaceModel marginal = runtime::ModelFor(m, off);
  EXPECT_EQ(marginal.vocal.Dims(), d);
  EXPECT_EQ(marginal.feature_columns, testing::TestModel().feature_columns);
  EXPECT_FALSE(marginal.feature_config.contains("phonetic"));
  for (std::size_t i = 0; i < m.vocal.outputs.size(); ++i) {
    EXPECT_EQ(marginal.vocal.outputs[i].mean, testing::TestModel().vocal.outputs[i].mean);
    EXPECT_EQ(marginal.vocal.outputs[i].covariance, testing::TestModel().vocal.outputs[i].covariance);
  }
  // Weight 0 is the same model; the stream kept, the model is unchanged.
  runtime::AnimateOptions zero;
  zero.phonetic_weight = 0;
  EXPECT_EQ(runtime::ModelFor(m, zero).vocal.Dims(), d);
  EXPECT_EQ(runtime::ModelFor(m, {}).vocal.Dims(), d + kPhonetic);
  // A model without the stream ignores both options.
  EXPECT_EQ(runtime::ModelFor(testing::TestModel(), off).vocal.Dims(), d);
}

TEST(PhoneticStream, TheWeightScalesTheStreamsLogDensity) {
  const model::VoxfaceModel m = WithStream();
  const Eigen::Index d = testing::TestModel().vocal.Dims();
  std::mt19937 rng(9);
  std::normal_distribution<double> z;
  Eigen::MatrixXd x(40, d + kPhonetic);
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (Eigen::Index c = 0; c < x.cols(); ++c) x(t, c) = m.vocal.outputs[t % m.vocal.States()].mean(c) + 0.5 * z(rng);
  runtime::AnimateOptions o;
  o.phonetic_weight = 0;
  const Eigen::MatrixXd b0 = LogB(m, o, x.leftCols(d));
  o.phonetic_weight = 1;
  const Eigen::MatrixXd b1 = LogB(m, o, x);
  o.phonetic_weight = 0.3;
  const Eigen::MatrixXd b3 = LogB(m, o, x);
  // With independent blocks the joint log-density is the acoustic one plus the stream's own.
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (int i = 0; i < m.vocal.States(); ++i) {
      const hmm::Gaussian& g = m.vocal.outputs[static_cast<std::size_t>(i)];
      double stream = 0;
      for (Eigen::Index k = d; k < d + kPhonetic; ++k) {
        const double v = g.covariance(k, k), r = x(t, k) - g.mean(k);
        stream += -0.5 * (std::log(2 * M_PI * v) + r * r / v);
      }
      ASSERT_NEAR(b1(t, i) - b0(t, i), stream, 1e-8 * (1 + std::abs(stream)));
      ASSERT_NEAR(b3(t, i) - b0(t, i), 0.3 * stream, 1e-8 * (1 + std::abs(stream)));
    }
  // --no-phonetic reads the acoustic columns only, as the marginal does.
  runtime::AnimateOptions off;
  off.phonetic = false;
  EXPECT_TRUE(LogB(m, off, x.leftCols(d)).isApprox(b0, 1e-12));
  // Out of range.
  o.phonetic_weight = 1.5;
  EXPECT_THROW(runtime::Animator(m, o), Error);
  o.phonetic_weight = -0.1;
  EXPECT_THROW(runtime::Animator(m, o), Error);
}

}  // namespace
}  // namespace vox::pipeline
