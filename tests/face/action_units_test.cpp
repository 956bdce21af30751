#include "face/action_units.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "face/face_vectors.h"
#include "face_test_util.h"

namespace vox::face {
namespace {

Eigen::MatrixXd RandomActivations(int t, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd a(t, n);
  for (int r = 0; r < t; ++r)
    for (int c = 0; c < n; ++c) a(r, c) = u(rng);
  return a;
}

TEST(ActionUnits, BasisIsScaledByInterOcularDistance) {
  const auto names = testing::TemplateNames();
  const ActionUnitBasis b = ActionUnitBasis::Build(names, testing::NeutralFace());
  EXPECT_DOUBLE_EQ(b.iod_px(), 100.0);
  EXPECT_EQ(b.units(), KnownActionUnits());
  // AU26 jaw drop moves the chin 0.10 IOD straight down (+y) per unit activation.
  const int au26 = 9, chin = FindPoint(names, "chin");
  EXPECT_EQ(b.units()[au26], "AU26");
  EXPECT_NEAR(b.basis()(au26, 2 * chin), 0.0, 1e-12);
  EXPECT_NEAR(b.basis()(au26, 2 * chin + 1), 10.0, 1e-12);
  // AU12 pulls the corners outwards and up: mouth_l left (-x), mouth_r right (+x), both -y.
  const int au12 = 4, ml = FindPoint(names, "mouth_l"), mr = FindPoint(names, "mouth_r");
  EXPECT_LT(b.basis()(au12, 2 * ml), 0);
  EXPECT_GT(b.basis()(au12, 2 * mr), 0);
  EXPECT_LT(b.basis()(au12, 2 * ml + 1), 0);
  // Doubling the face doubles the displacements.
  const ActionUnitBasis big = ActionUnitBasis::Build(names, 2.0 * testing::NeutralFace());
  EXPECT_TRUE(big.basis().isApprox(2.0 * b.basis()));
}

TEST(ActionUnits, KnownActivationsAreRecoveredExactly) {
  ActionUnitOptions o;
  o.units = {"AU1", "AU2", "AU4", "AU12", "AU15", "AU25", "AU26"};
  const auto names = testing::TemplateNames();
  const ActionUnitBasis b = ActionUnitBasis::Build(names, testing::NeutralFace(), o);
  ASSERT_EQ(b.rank(), 7);
  const Eigen::MatrixXd a = RandomActivations(50, 7, 1);
  const Eigen::MatrixXd points = b.Reconstruct(a);
  EXPECT_LT((b.Fit(points) - a).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ActionUnits, FullSetReconstructsAnyCodedFace) {
  const ActionUnitBasis b = ActionUnitBasis::Build(testing::TemplateNames(), testing::NeutralFace());
  // 11 units on 16 points in 2D overlap (8 mouth units, fewer mouth directions): rank-deficient,
  // so the coding is the minimum-norm one, and it reproduces every face the units can make.
  EXPECT_LT(b.rank(), 11);
  EXPECT_GE(b.rank(), 8);
  const Eigen::MatrixXd points = b.Reconstruct(RandomActivations(30, 11, 2));
  const Eigen::MatrixXd coded = b.Fit(points);
  EXPECT_LT((b.Reconstruct(coded) - points).cwiseAbs().maxCoeff(), 1e-9);
  // Motion outside the units' span (a sideways nose shift) is not reproduced: a lossy code.
  Eigen::MatrixXd shifted = b.Reconstruct(Eigen::MatrixXd::Zero(1, 11));
  shifted(0, 8) += 5.0;
  EXPECT_NEAR((b.Reconstruct(b.Fit(shifted)) - shifted).norm(), 5.0, 1e-9);
}

TEST(ActionUnits, MissingPointsGetZeroDisplacementAndInactiveUnits) {
  auto names = testing::TemplateNames();
  Eigen::RowVectorXd neutral = testing::NeutralFace();
  // Drop every brow point (the last six) and add an unknown "ear" point.
  names.resize(10);
  names.push_back("ear_l");
  Eigen::RowVectorXd face(22);
  face << neutral.head(20), 60, 120;
  const ActionUnitBasis b = ActionUnitBasis::Build(names, face);
  EXPECT_FALSE(b.active(0));  // AU1: brows only
  EXPECT_FALSE(b.active(2));  // AU4
  EXPECT_TRUE(b.active(9));   // AU26
  EXPECT_EQ(b.basis().col(20).cwiseAbs().maxCoeff(), 0.0);  // ear_l never moves
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(1, 11);
  a(0, 9) = 0.7;
  const Eigen::MatrixXd coded = b.Fit(b.Reconstruct(a));
  EXPECT_EQ(coded(0, 0), 0.0);  // inactive units code to exactly 0
  EXPECT_LT((b.Reconstruct(coded) - b.Reconstruct(a)).cwiseAbs().maxCoeff(), 1e-9);
  // Without the eye corners there is no scale.
  std::vector<std::string> no_eyes(names.begin() + 4, names.end());
  EXPECT_THROW(ActionUnitBasis::Build(no_eyes, face.tail(14)), Error);
}

TEST(ActionUnits, RejectsUnknownUnitsAndShapes) {
  ActionUnitOptions o;
  o.units = {"AU99"};
  EXPECT_THROW(o.Validate(), Error);
  o.units = {"AU1", "AU1"};
  EXPECT_THROW(o.Validate(), Error);
  EXPECT_THROW(ActionUnitBasis::Build(testing::TemplateNames(), Eigen::RowVectorXd::Zero(30)), Error);
  const ActionUnitBasis b = ActionUnitBasis::Build(testing::TemplateNames(), testing::NeutralFace());
  EXPECT_THROW(b.Fit(Eigen::MatrixXd::Zero(2, 30)), Error);
  EXPECT_THROW(b.Reconstruct(Eigen::MatrixXd::Zero(2, 3)), Error);
}

}  // namespace
}  // namespace vox::face
