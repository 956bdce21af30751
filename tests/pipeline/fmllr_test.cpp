// fMLLR (runtime/fmllr.h): a known affine distortion of an HMM's own samples is undone, EM never
// lowers its objective, the phonetic columns stay as they are, and the transform `voxface adapt`
// stores survives the model file and is what animate then applies.
#include "runtime/fmllr.h"

#include <gtest/gtest.h>

#include <random>

#include "animate_test_util.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"
#include "runtime/voice_adaptation.h"

namespace vox::runtime {
namespace {

// Three states over 2 statics, their 2 deltas and one phonetic column, full covariances.
hmm::GaussianHmm SmallHmm() {
  hmm::GaussianHmm m;
  m.initial = Eigen::Vector3d(0.5, 0.3, 0.2);
  m.transition.resize(3, 3);
  m.transition << 0.8, 0.15, 0.05, 0.1, 0.8, 0.1, 0.05, 0.15, 0.8;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int s = 0; s < 3; ++s) {
    hmm::Gaussian g;
    g.mean = Eigen::VectorXd::NullaryExpr(5, [&] { return 3.0 * n(rng); });
    Eigen::MatrixXd r = Eigen::MatrixXd::NullaryExpr(5, 5, [&] { return 0.4 * n(rng); });
    g.covariance = r * r.transpose() + 0.3 * Eigen::MatrixXd::Identity(5, 5);
    m.outputs.push_back(g);
  }
  m.Validate();
  return m;
}

const std::vector<std::pair<int, int>> kBlocks = {{0, 2}, {2, 2}};

// The model's samples, each block moved by x = A^-1 (y - b): the transform to recover is (A, b).
struct Distorted {
  Eigen::MatrixXd x;
  FeatureTransform truth;
};
Distorted Distort(const hmm::GaussianHmm& m, int frames) {
  Distorted d;
  d.x = hmm::SampleHmm(m, frames, 11).observations;
  FeatureTransform::Block a{0, Eigen::Matrix2d{{1.2, 0.3}, {-0.1, 0.8}}, Eigen::Vector2d(0.5, -0.4)};
  FeatureTransform::Block b{2, Eigen::Matrix2d{{0.9, -0.2}, {0.25, 1.1}}, Eigen::Vector2d(-0.3, 0.2)};
  d.truth.blocks = {a, b};
  for (const FeatureTransform::Block& k : d.truth.blocks) {
    auto cols = d.x.middleCols(k.first, 2);
    const Eigen::MatrixXd back = (cols.rowwise() - k.b.transpose()) * k.A.inverse().transpose();
    cols = back;
  }
  return d;
}

TEST(Fmllr, UndoesAKnownAffineDistortion) {
  const hmm::GaussianHmm m = SmallHmm();
  const Distorted d = Distort(m, 6000);
  FmllrOptions o;
  o.prior_frames = 0;  // no pull to the identity: the data alone
  o.iterations = 6;
  ASSERT_GE(6000, o.full_from_frames);  // every entry free
  const FmllrResult r = EstimateFmllr(m, d.x, kBlocks, o);
  ASSERT_EQ(r.transform.blocks.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT((r.transform.blocks[k].A - d.truth.blocks[k].A).cwiseAbs().maxCoeff(), 0.05) << "block " << k;
    EXPECT_LT((r.transform.blocks[k].b - d.truth.blocks[k].b).cwiseAbs().maxCoeff(), 0.08) << "block " << k;
  }
  // EM: the objective (log-likelihood with log|A|) never decreases, and rises from the identity.
  ASSERT_EQ(r.log_likelihood.size(), 7u);
  for (std::size_t i = 1; i < r.log_likelihood.size(); ++i)
    EXPECT_GE(r.log_likelihood[i], r.log_likelihood[i - 1] - 1e-9) << "pass " << i;
  EXPECT_GT(r.log_likelihood.back(), r.log_likelihood.front() + 0.1);
  // The transform applied: the acoustic columns back where the model drew them (within the
  // estimate's error), the phonetic column untouched.
  Eigen::MatrixXd x = d.x;
  ApplyTransform(r.transform, &x);
  const Eigen::MatrixXd y = hmm::SampleHmm(m, 6000, 11).observations;
  EXPECT_LT((x - y).leftCols(4).cwiseAbs().maxCoeff(), 0.6);
  EXPECT_EQ(x.col(4), y.col(4));
}

TEST(Fmllr, ThePriorHoldsAShortInputNearTheIdentity) {
  const hmm::GaussianHmm m = SmallHmm();
  const Distorted d = Distort(m, 60);
  FmllrOptions o;  // the default prior, 100 frames' worth, against 60 frames
  const FmllrResult r = EstimateFmllr(m, d.x, kBlocks, o);
  FmllrOptions none = o;
  none.prior_frames = 0;
  const FmllrResult free = EstimateFmllr(m, d.x, kBlocks, none);
  const auto from_identity = [](const FeatureTransform& f) {
    double s = 0;
    for (const auto& k : f.blocks) s += (k.A - Eigen::MatrixXd::Identity(2, 2)).squaredNorm() + k.b.squaredNorm();
    return s;
  };
  EXPECT_LT(from_identity(r.transform), from_identity(free.transform));
  // Under full_from_frames only the diagonals are free: the off-diagonal entries stay 0.
  ASSERT_LT(60, o.full_from_frames);
  for (const auto& k : r.transform.blocks) {
    EXPECT_EQ(k.A(0, 1), 0.0);
    EXPECT_EQ(k.A(1, 0), 0.0);
    EXPECT_NE(k.A(0, 0), 1.0);
  }
  for (std::size_t i = 1; i < r.log_likelihood.size(); ++i) EXPECT_GE(r.log_likelihood[i], r.log_likelihood[i - 1] - 1e-9);
  // Under the minimum: a clear error naming both counts.
  FmllrOptions more = o;
  more.min_frames = 61;
  try {
    EstimateFmllr(m, d.x, kBlocks, more);
    FAIL() << "estimated from too few frames";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("60 frames of speech, at least 61"), std::string::npos) << e.what();
  }
  more.prior_frames = -1;
  EXPECT_THROW(more.Validate(), OptionError);
}

TEST(Fmllr, BlocksAreTheStaticsThenTheirDeltas) {
  EXPECT_EQ(TransformBlocks({"a", "b", "d_a", "d_b", "ph_sil"}, 4), kBlocks);
  EXPECT_EQ(TransformBlocks({"a", "b", "c"}, 3), (std::vector<std::pair<int, int>>{{0, 3}}));
  EXPECT_EQ(TransformBlocks({"a", "b", "d_b", "d_a"}, 4), (std::vector<std::pair<int, int>>{{0, 4}}));
}

TEST(Fmllr, TheStoredFormRoundTripsAndRefusesNonsense) {
  const Distorted d = Distort(SmallHmm(), 10);
  const FeatureTransform back = TransformFromJson(ToJson(d.truth), 4);
  ASSERT_EQ(back.blocks.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.blocks[k].A, d.truth.blocks[k].A);
    EXPECT_EQ(back.blocks[k].b, d.truth.blocks[k].b);
  }
  const auto refused = [](nlohmann::json j, int dims, const std::string& says) {
    try {
      TransformFromJson(j, dims);
      ADD_FAILURE() << "accepted " << j.dump();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  const nlohmann::json good = ToJson(d.truth);
  refused(good, 6, "cover 4 of the 6");
  nlohmann::json flipped = good;
  flipped["blocks"][0]["A"] = {{0.0, 1.0}, {1.0, 0.0}};  // det -1
  refused(flipped, 4, "flips orientation");
  nlohmann::json nan = good;
  nan["blocks"][1]["b"][0] = "x";
  refused(nan, 4, "b(0) is not a number");
  refused(nlohmann::json::object(), 4, "no \"blocks\"");
}

// `adapt` stores the transform with the warp; animate applies it (the motion moves), the file
// keeps it, and the same audio gives the same transform.
TEST(Fmllr, AdaptStoresTheTransformAndAnimateAppliesIt) {
  const model::VoxfaceModel& m = pipeline::testing::NormalizedTestModel();
  model::VoxfaceModel with = m;
  with.feature_config["reference_f0_hz"] = 120.0;
  const std::vector<float> x = pipeline::testing::Recording({0.5, 0.8, 0.4, 0.8, 0.5, 0.8, 0.5}, 150);
  const auto adapt = [&] {
    std::vector<std::unique_ptr<audio::AudioSource>> audio;
    audio.push_back(pipeline::testing::MemorySource(x));
    return AdaptToVoice(with, audio);
  };
  const VoiceAdaptation a = adapt();
  ASSERT_FALSE(a.transform.empty());
  EXPECT_GT(a.transform_frames, 50);
  EXPECT_GE(a.log_likelihood_after, a.log_likelihood_before);
  EXPECT_EQ(ToJson(adapt().transform), ToJson(a.transform)) << "deterministic";
  const model::VoxfaceModel adapted = Adapted(with, a);
  EXPECT_EQ(adapted.provenance["adaptation"]["method"], "vtln-pitch+fmllr");
  const model::VoxfaceModel reread = model::ParseModel(model::SerializeModel(adapted), "adapted.vxf");
  EXPECT_EQ(reread.feature_config["fmllr"], adapted.feature_config["fmllr"]);
  // A damaged transform is the model's error, found on load (where it is named by its file).
  model::VoxfaceModel damaged = adapted;
  auto& a00 = damaged.feature_config["fmllr"]["blocks"][0]["A"][0][0];
  a00 = -a00.get<double>();
  try {
    damaged.Validate();
    FAIL() << "a transform that flips a column's sign validated";
  } catch (const Error& e) {
    EXPECT_NE(DescribeException(e).find("model feature transform: fMLLR"), std::string::npos) << DescribeException(e);
  }
  // The adapted model's features are the warped features through the stored transform.
  AnimateOptions warped;
  warped.warp = a.warp;
  auto s1 = pipeline::testing::MemorySource(x);
  auto s2 = pipeline::testing::MemorySource(x);
  Eigen::MatrixXd expected = Animator(with, warped).Features(*s1);
  const Eigen::MatrixXd unmoved = expected;
  ApplyTransform(a.transform, &expected);
  EXPECT_GT((expected - unmoved).cwiseAbs().maxCoeff(), 0.01) << "the transform moves the features";
  const Eigen::MatrixXd got = Animator(reread, {}).Features(*s2);
  ASSERT_EQ(got.rows(), expected.rows());
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace vox::runtime
