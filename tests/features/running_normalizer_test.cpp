// The running form of per-utterance normalisation against the utterance form and known inputs.
#include "features/running_normalizer.h"

#include <random>

#include <gtest/gtest.h>

#include "core/error.h"

namespace vox::features {
namespace {

Eigen::MatrixXd Normalised(const RunningNormalizationOptions& o, const Eigen::MatrixXd& x) {
  FeatureTable table;
  RunningNormalizingSink sink(o, &table);
  sink.Begin({"a", "b", "c"});
  for (Eigen::Index t = 0; t < x.rows(); ++t) {
    const Eigen::RowVectorXd row = x.row(t);
    sink.Row(t, 0.04 * t, row.data());
  }
  sink.End();
  return table.values;
}

Eigen::MatrixXd Gaussian(Eigen::Index rows, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd x(rows, 3);
  for (Eigen::Index t = 0; t < rows; ++t) x.row(t) << 5 + 2 * n(rng), -3 + 0.5 * n(rng), 40 + 10 * n(rng);
  return x;
}

TEST(RunningNormalization, WithinItsMemoryTheLastRowIsTheUtteranceForm) {
  const Eigen::MatrixXd x = Gaussian(60, 1);
  RunningNormalizationOptions o;
  o.memory_frames = 125;
  const Eigen::MatrixXd running = Normalised(o, x);
  Eigen::MatrixXd utterance = x;
  NormalizeColumns(o.normalization, &utterance);
  EXPECT_LT((running.row(59) - utterance.row(59)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RunningNormalization, CausalAndSettlesToUnitScale) {
  const Eigen::MatrixXd x = Gaussian(4000, 2);
  RunningNormalizationOptions o;
  const Eigen::MatrixXd all = Normalised(o, x);
  const Eigen::MatrixXd prefix = Normalised(o, x.topRows(1000));
  EXPECT_EQ(prefix, all.topRows(1000)) << "a row depends on later rows";
  const Eigen::MatrixXd late = all.bottomRows(3000);
  for (Eigen::Index c = 0; c < 3; ++c) {
    const double mean = late.col(c).mean();
    const double sd = std::sqrt((late.col(c).array() - mean).square().mean());
    EXPECT_NEAR(mean, 0, 0.05) << c;
    EXPECT_NEAR(sd, 1, 0.05) << c;
  }
}

TEST(RunningNormalization, ALevelChangeIsForgotten) {
  Eigen::MatrixXd x = Gaussian(3000, 3);
  x.bottomRows(1500).array() += 20;  // a new microphone's offset, half way through
  RunningNormalizationOptions o;
  const Eigen::MatrixXd y = Normalised(o, x);
  // Right after the step the rows are far off; five memories later they are centred again.
  EXPECT_GT(y.block(1500, 0, 10, 1).mean(), 3);
  EXPECT_NEAR(y.block(1500 + 5 * o.memory_frames, 0, 500, 1).mean(), 0, 0.15);
}

TEST(RunningNormalization, FloorsBoundTheScalingAndAreChecked) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Constant(200, 3, 1.0);
  x(199, 0) = 1.5;  // a steady input's tiny residue
  RunningNormalizationOptions o;
  o.normalization.stddev_floor = {1.0, 1.0, 1.0};
  const Eigen::MatrixXd y = Normalised(o, x);
  EXPECT_LT(std::abs(y(199, 0)), 0.5);  // divided by the floor, not by its own ~0.03
  o.normalization.stddev_floor = {1.0};
  EXPECT_THROW(Normalised(o, x), Error);
  o.memory_frames = 0;
  EXPECT_THROW(RunningNormalizingSink(o, nullptr), Error);
}

}  // namespace
}  // namespace vox::features
