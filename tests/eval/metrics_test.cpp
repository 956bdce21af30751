#include "eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace vox::eval {
namespace {

const std::vector<std::string> kNames = {"eye_l_outer", "eye_r_outer", "lip_upper_mid",
                                         "lip_lower_mid"};

// Eyes (0,0) and (10,0), upper lip (5,5), lower lip (5, 5 + opening[t]).
Eigen::MatrixXd Face(const std::vector<double>& opening) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(opening.size()), 8);
  for (std::size_t t = 0; t < opening.size(); ++t)
    m.row(static_cast<Eigen::Index>(t)) << 0, 0, 10, 0, 5, 5, 5, 5 + opening[t];
  return m;
}

TEST(Metrics, IdenticalTrajectoriesScoreZeroAndPerfectR) {
  const Eigen::MatrixXd truth = Face({2, 4, 3, 6});
  const TrajectoryMetrics m = EvaluateTrajectory(truth, truth, kNames);
  EXPECT_EQ(m.err, 0.0);
  EXPECT_EQ(m.rmse_px, 0.0);
  EXPECT_EQ(m.vel_rmse_px, 0.0);
  EXPECT_TRUE(m.mouth_r_defined);
  EXPECT_NEAR(m.mouth_r, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.iod_px, 10.0);
  EXPECT_EQ(m.frames, 4);
}

TEST(Metrics, OrthogonalMotionGivesErrOne) {
  const Eigen::RowVectorXd rest = Face({2}).row(0);
  Eigen::MatrixXd truth = rest.replicate(2, 1), pred = truth;
  truth(0, 7) += 1;  // truth moves the lower lip down, then up
  truth(1, 7) -= 1;
  pred(0, 4) += 3;  // the prediction moves the upper lip sideways instead
  pred(1, 4) += 3;
  EXPECT_NEAR(EvaluateTrajectory(pred, truth, kNames, {}, rest).err, 1.0, 1e-12);
}

TEST(Metrics, OppositeMotionIsLargeButFinite) {
  const Eigen::RowVectorXd rest = Face({2}).row(0);
  Eigen::MatrixXd truth = rest.replicate(3, 1), pred = truth;
  for (int t = 0; t < 3; ++t) {
    truth(t, 7) += t;
    pred(t, 7) -= t;
  }
  const TrajectoryMetrics m = EvaluateTrajectory(pred, truth, kNames, {}, rest);
  EXPECT_TRUE(std::isfinite(m.err));
  EXPECT_NEAR(m.err, 2e12, 1e3);  // 4|b|^2 / (1e-12 * 2|b|^2)
  EXPECT_EQ(m.err_denominator, 0.0);
  EXPECT_NEAR(m.mouth_r, -1.0, 1e-12);
}

TEST(Metrics, HandComputedOffsetPrediction) {
  const Eigen::MatrixXd truth = Face({2, 4});
  // Every point off by (3, 4): 5 px everywhere, no velocity error, same mouth motion.
  Eigen::MatrixXd pred = truth;
  for (int k = 0; k < 8; k += 2) {
    pred.col(k).array() += 3;
    pred.col(k + 1).array() += 4;
  }
  const TrajectoryMetrics m = EvaluateTrajectory(pred, truth, kNames);
  // Centred by the truth mean: y = +-1 at the lower lip, x = y + d; |d|^2 = 8 * 25 = 200,
  // |2y + d|^2 = 4 * 2 + 4 * (4 * -1 + 4 * 1) + 200 = 208.
  EXPECT_DOUBLE_EQ(m.err_numerator, 200.0);
  EXPECT_DOUBLE_EQ(m.err_denominator, 208.0);
  EXPECT_DOUBLE_EQ(m.err, 200.0 / 208.0);
  EXPECT_DOUBLE_EQ(m.rmse_px, 5.0);
  EXPECT_DOUBLE_EQ(m.rmse_iod, 0.5);
  EXPECT_EQ(m.vel_rmse_px, 0.0);
  EXPECT_NEAR(m.mouth_r, 1.0, 1e-12);
}

TEST(Metrics, HandComputedVelocityAndMouthR) {
  const Eigen::MatrixXd truth = Face({2, 4, 2});
  const Eigen::MatrixXd pred = Face({2, 6, 2});  // the lower lip 2 px too low at frame 1
  const TrajectoryMetrics m = EvaluateTrajectory(pred, truth, kNames);
  EXPECT_DOUBLE_EQ(m.rmse_px, std::sqrt(4.0 / 12.0));       // one 2 px error in 12 points
  EXPECT_DOUBLE_EQ(m.vel_rmse_px, std::sqrt(8.0 / 8.0));    // +2 then -2 in 8 point-velocities
  EXPECT_NEAR(m.mouth_r, 1.0, 1e-12);                       // same shape, larger amplitude
  // Openings 2, 6, 2 against 2, 4, 2: twice the swing about the mean.
  EXPECT_NEAR(m.mouth_sd_ratio, 2.0, 1e-12);
}

TEST(Metrics, ConstantMouthIsFlaggedNotNan) {
  const TrajectoryMetrics m = EvaluateTrajectory(Face({3, 3, 3}), Face({2, 4, 3}), kNames);
  EXPECT_FALSE(m.mouth_r_defined);
  EXPECT_EQ(m.mouth_r, 0.0);
  EXPECT_EQ(m.mouth_sd_ratio, 0.0) << "a still prediction moves 0 % of the truth";
  EXPECT_EQ(EvaluateTrajectory(Face({2, 4, 3}), Face({3, 3, 3}), kNames).mouth_sd_ratio, 0.0)
      << "a still truth: no ratio";
  bool defined = true;
  EXPECT_EQ(PearsonR(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1), 0, &defined), 0.0);
  EXPECT_FALSE(defined);
}

TEST(Metrics, ReferenceFaceChangesOnlyTheCentring) {
  const Eigen::MatrixXd truth = Face({2, 4, 3});
  const Eigen::MatrixXd pred = Face({2, 3, 3});
  const Eigen::RowVectorXd rest = Face({0}).row(0);
  const TrajectoryMetrics own = EvaluateTrajectory(pred, truth, kNames);
  const TrajectoryMetrics ref = EvaluateTrajectory(pred, truth, kNames, {}, rest);
  EXPECT_DOUBLE_EQ(own.err_numerator, ref.err_numerator);  // x - y does not depend on the centre
  // Centred on a closed mouth, x + y is larger: openings 4, 7, 6 -> 16 + 49 + 36.
  EXPECT_DOUBLE_EQ(ref.err_denominator, 101.0);
  EXPECT_DOUBLE_EQ(own.rmse_px, ref.rmse_px);
}

TEST(Metrics, PooledSumsPartsAndKeepsSequencesApart) {
  const Eigen::MatrixXd t1 = Face({2, 4, 3}), p1 = Face({2, 5, 3});
  Eigen::MatrixXd t2 = Face({1, 1, 4, 2}), p2 = Face({1, 2, 2, 2});
  t2.array() += 100;  // a far-away second clip: a velocity across the cut would be huge
  p2.array() += 100;
  const TrajectoryMetrics a = EvaluateTrajectory(p1, t1, kNames);
  const TrajectoryMetrics b = EvaluateTrajectory(p2, t2, kNames);
  const TrajectoryMetrics pooled = EvaluatePooled({p1, p2}, {t1, t2}, kNames);
  EXPECT_DOUBLE_EQ(pooled.err, (a.err_numerator + b.err_numerator) /
                                   (a.err_denominator + b.err_denominator));
  EXPECT_DOUBLE_EQ(pooled.rmse_px, std::sqrt((a.rmse_px * a.rmse_px * 12 + b.rmse_px * b.rmse_px * 16) / 28));
  EXPECT_NEAR(pooled.vel_rmse_px,
              std::sqrt((a.vel_rmse_px * a.vel_rmse_px * 8 + b.vel_rmse_px * b.vel_rmse_px * 12) / 20),
              1e-12);
  EXPECT_EQ(pooled.frames, 7);
  EXPECT_TRUE(pooled.mouth_r_defined);
}

TEST(Metrics, RejectsBadInputWithOneLine) {
  const Eigen::MatrixXd f = Face({2, 3});
  EXPECT_THROW(EvaluateTrajectory(f, f.leftCols(6), kNames), Error);
  EXPECT_THROW(EvaluateTrajectory(f, f, {"a", "b", "c", "d"}), Error);
  Eigen::MatrixXd nan = f;
  nan(1, 1) = std::nan("");
  EXPECT_THROW(EvaluateTrajectory(nan, f, kNames), Error);
  EXPECT_THROW(EvaluatePooled({f}, {f, f}, kNames), Error);
  Eigen::MatrixXd blind = f;
  blind.col(2).setZero();  // right eye onto the left: IOD 0
  try {
    EvaluateTrajectory(f, blind, kNames);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("inter-ocular distance 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace vox::eval
