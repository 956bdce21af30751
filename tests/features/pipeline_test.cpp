// FeaturePipeline: block-size independence, analysis-rate framing, deltas, normalisation,
// column names, digital silence, and never a NaN.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "features/deltas.h"
#include "features/feature_pipeline.h"
#include "features/feature_test_util.h"
#include "core/error.h"

namespace vox::features {
namespace {

const std::vector<FeatureGroup> kAllGroups = {
    FeatureGroup::kRastaPlp, FeatureGroup::kPlp,    FeatureGroup::kLpc,  FeatureGroup::kLpcc,
    FeatureGroup::kFormants, FeatureGroup::kEnergy, FeatureGroup::kBands, FeatureGroup::kPitch};

std::vector<float> Speechlike(int rate) {
  auto x = testing::SynthVowel(120.0, {700, 1200, 2500}, {80, 100, 150}, rate, 1.2);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (std::size_t i = x.size() / 2; i < x.size(); ++i) x[i] = static_cast<float>(noise(rng));
  return x;
}

TEST(FeaturePipeline, BlockSizeDoesNotMatter) {
  const auto x = Speechlike(16000);
  FeaturePipelineOptions options;
  options.features.groups = kAllGroups;
  options.deltas = true;
  const FeatureTable whole = testing::ExtractInBlocks(x, options, x.size());
  const FeatureTable tiny = testing::ExtractInBlocks(x, options, 37);
  ASSERT_EQ(whole.values.rows(), 30);  // 1.2 s at 25 fps
  ASSERT_EQ(whole.values.rows(), tiny.values.rows());
  EXPECT_EQ((whole.values - tiny.values).cwiseAbs().maxCoeff(), 0.0);
}

TEST(FeaturePipeline, AnalysisRateUsesRastamatFraming) {
  const auto x = Speechlike(16000);
  FeaturePipelineOptions options;
  options.analysis_rate = true;
  const FeatureTable t = testing::ExtractInBlocks(x, options, 4096);
  EXPECT_EQ(t.values.rows(), (19200 - 400) / 160 + 1);
  EXPECT_NEAR(t.times[0], 0.0125, 1e-12);
  EXPECT_NEAR(t.times[10], 0.1125, 1e-12);
}

TEST(FeaturePipeline, ColumnNames) {
  FeaturePipelineOptions options;
  options.features.groups = kAllGroups;
  options.features.lpc.order = 4;
  options.deltas = true;
  const FeaturePipeline p(options, 16000, "test");
  const auto& c = p.column_names();
  const std::vector<std::string> expected_head = {
      "rasta_plp_0", "rasta_plp_1", "rasta_plp_2", "rasta_plp_3", "rasta_plp_4", "rasta_plp_5",
      "rasta_plp_6", "rasta_plp_7", "rasta_plp_8", "plp_0",       "plp_1",       "plp_2",
      "plp_3",       "plp_4",       "plp_5",       "plp_6",       "plp_7",       "plp_8",
      "lpc_1",       "lpc_2",       "lpc_3",       "lpc_4",       "lpcc_1",      "lpcc_2",
      "lpcc_3",      "lpcc_4",      "f1_hz",       "f1_bw",       "f2_hz",       "f2_bw",
      "f3_hz",       "f3_bw",       "energy",      "energy_80_1000", "energy_1000_3000",
      "energy_3000_8000", "f0_hz",  "voicing"};
  ASSERT_EQ(c.size(), 2 * expected_head.size());
  for (std::size_t i = 0; i < expected_head.size(); ++i) {
    EXPECT_EQ(c[i], expected_head[i]);
    EXPECT_EQ(c[i + expected_head.size()], "d_" + expected_head[i]);
  }
  EXPECT_THROW(ParseFeatureGroups("rasta-plp,mfcc"), Error);
  EXPECT_EQ(ParseFeatureGroups("pitch,energy,pitch").size(), 2u);
}

TEST(FeaturePipeline, StreamingDeltasMatchDeltasM) {
  const auto x = Speechlike(16000);
  FeaturePipelineOptions options;
  options.analysis_rate = true;
  const FeatureTable base = testing::ExtractInBlocks(x, options, 1000);
  options.deltas = true;
  const FeatureTable with = testing::ExtractInBlocks(x, options, 1000);
  const Eigen::Index d = base.values.cols();
  ASSERT_EQ(with.values.cols(), 2 * d);
  EXPECT_EQ((with.values.leftCols(d) - base.values).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((with.values.rightCols(d) - Deltas(base.values)).cwiseAbs().maxCoeff(), 1e-9);
  // deltas.m on a ramp: slope 1 per frame gives sum_k 2k^2 = 60 away from the edges.
  Eigen::MatrixXd ramp(20, 1);
  for (int t = 0; t < 20; ++t) ramp(t, 0) = t;
  EXPECT_DOUBLE_EQ(Deltas(ramp)(10, 0), 60.0);
  EXPECT_DOUBLE_EQ(Deltas(ramp)(0, 0), 1 * 1 + 2 * 2 + 3 * 3 + 4 * 4);  // edge repetition
}

TEST(FeaturePipeline, NormalizationGivesZeroMeanUnitVariance) {
  const auto x = Speechlike(16000);
  FeaturePipelineOptions options;
  options.normalize = true;
  options.analysis_rate = true;
  FeatureTable table;
  NormalizingSink sink(options.normalization, &table);
  FeaturePipeline pipeline(options, 16000, "test");
  pipeline.Push(x.data(), x.size(), &sink);
  pipeline.Finish(&sink);
  const Eigen::VectorXd mean = table.values.colwise().mean();
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::MatrixXd centred = table.values.rowwise() - mean.transpose();
  const Eigen::VectorXd var = centred.colwise().squaredNorm() / table.values.rows();
  EXPECT_LT((var.array() - 1.0).abs().maxCoeff(), 1e-9);
}

TEST(FeaturePipeline, DigitalSilenceIsFiniteAndUnvoiced) {
  const std::vector<float> x(16000 * 2, 0.0f);
  for (int rate : {16000, 8000}) {
    FeaturePipelineOptions options;
    options.features.groups = kAllGroups;
    options.deltas = true;
    const FeatureTable t = testing::ExtractInBlocks(x, options, 3000, rate);
    EXPECT_TRUE(t.values.allFinite());
    const int voicing = t.Column("voicing");
    const int f0 = t.Column("f0_hz");
    EXPECT_EQ(t.values.col(voicing).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(t.values.col(f0).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(FeaturePipeline, LoudClippedNoiseIsFinite) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<float> x(16000);
  for (auto& v : x) v = u(rng) > 0 ? 1.0f : -1.0f;
  for (int i = 4000; i < 8000; ++i) x[i] = 1.0f;  // DC step: a degenerate LPC frame
  FeaturePipelineOptions options;
  options.features.groups = kAllGroups;
  options.deltas = true;
  EXPECT_TRUE(testing::ExtractInBlocks(x, options, 999).values.allFinite());
}

TEST(FeaturePipeline, TooShortInputNamesTheFile) {
  FeaturePipelineOptions options;
  FeaturePipeline p(options, 16000, "tiny.wav");
  FeatureTable t;
  std::vector<float> x(300, 0.1f);
  p.Push(x.data(), x.size(), &t);
  try {
    p.Finish(&t);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tiny.wav"), std::string::npos);
  }
}

}  // namespace
}  // namespace vox::features
