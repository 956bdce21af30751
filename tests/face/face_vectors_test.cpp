#include "face/face_vectors.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "face_test_util.h"

namespace vox::face {
namespace {

// Clips of the template face whose mouth opens and whose brows rise, plus tracker jitter.
std::vector<Eigen::MatrixXd> Clips(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> jitter(0, 0.05);
  const Eigen::RowVectorXd neutral = testing::NeutralFace();
  std::vector<Eigen::MatrixXd> clips;
  for (int len : {40, 25, 60}) {
    Eigen::MatrixXd c(len, 32);
    for (int t = 0; t < len; ++t) {
      c.row(t) = neutral;
      const double open = 8 * std::sin(0.3 * t + len), brow = 3 * std::cos(0.11 * t);
      c(t, 17) += open;       // lip_lower_mid y
      c(t, 19) += 1.2 * open;  // chin y
      for (int b : {21, 23, 25, 27, 29, 31}) c(t, b) -= brow;
      for (int k = 0; k < 32; ++k) c(t, k) += jitter(rng);
    }
    clips.push_back(c);
  }
  return clips;
}

TEST(StackVelocities, FirstFrameZeroThenDifferences) {
  Eigen::MatrixXd y(3, 2);
  y << 1, 2, 4, 1, 5, 7;
  Eigen::MatrixXd expected(3, 4);
  expected << 1, 2, 0, 0, 4, 1, 3, -1, 5, 7, 1, 6;
  EXPECT_EQ(StackVelocities(y), expected);
  EXPECT_EQ(StackVelocities(Eigen::MatrixXd(0, 2)).cols(), 4);
}

TEST(FaceSpace, ObservationsArePositionsAndVelocitiesPerClip) {
  const auto clips = Clips(1);
  const FaceSpace space = FaceSpace::Fit(clips, testing::TemplateNames(), PcaOptions{});
  // Two real motions (mouth, brows) plus small jitter: 98% needs few components.
  EXPECT_GE(space.components(), 2);
  EXPECT_LT(space.components(), 10);
  const auto obs = space.Observations(clips);
  ASSERT_EQ(obs.size(), clips.size());
  const int k = space.components();
  for (std::size_t i = 0; i < clips.size(); ++i) {
    ASSERT_EQ(obs[i].rows(), clips[i].rows());
    ASSERT_EQ(obs[i].cols(), 2 * k);
    const Eigen::MatrixXd y = space.Positions(clips[i]);
    EXPECT_TRUE(obs[i].leftCols(k).isApprox(y));
    // Frame 0 of every clip has zero velocity: no velocity across a clip boundary.
    EXPECT_EQ(obs[i].block(0, k, 1, k).cwiseAbs().maxCoeff(), 0.0);
    for (Eigen::Index t = 1; t < y.rows(); ++t)
      EXPECT_LT((obs[i].block(t, k, 1, k) - (y.row(t) - y.row(t - 1))).norm(), 1e-12);
  }
}

TEST(FaceSpace, PointsRoundTripThroughTheSpace) {
  const auto clips = Clips(2);
  PcaOptions all;
  all.variance_fraction = 1.0;
  const FaceSpace space = FaceSpace::Fit(clips, testing::TemplateNames(), all);
  EXPECT_LT((space.ToPoints(space.Positions(clips[1])) - clips[1]).cwiseAbs().maxCoeff(), 1e-9);
  const FaceSpace reduced = FaceSpace::Fit(clips, testing::TemplateNames(), PcaOptions{});
  // The 98% space loses only jitter-sized detail.
  EXPECT_LT((reduced.ToPoints(reduced.Positions(clips[0])) - clips[0]).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_EQ(reduced.mean_face().size(), 32);
  const FaceSpace again = FaceSpace::FromParts(reduced.point_names(), reduced.pca());
  EXPECT_EQ(again.Positions(clips[0]), reduced.Positions(clips[0]));
}

TEST(FaceSpace, RejectsMismatchedOrBadClips) {
  auto clips = Clips(3);
  auto names = testing::TemplateNames();
  names.pop_back();
  EXPECT_THROW(FaceSpace::Fit(clips, names, PcaOptions{}), Error);  // 15 names, 32 columns
  names.push_back("chin");
  EXPECT_THROW(FaceSpace::Fit(clips, names, PcaOptions{}), Error);  // duplicate name
  clips[2](5, 3) = std::nan("");
  EXPECT_THROW(FaceSpace::Fit(clips, testing::TemplateNames(), PcaOptions{}), Error);
  EXPECT_EQ(FindPoint(testing::TemplateNames(), "chin"), 9);
  EXPECT_EQ(FindPoint(testing::TemplateNames(), "ear"), -1);
}

}  // namespace
}  // namespace vox::face
