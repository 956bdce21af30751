#include "eval/ridge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/error.h"

namespace vox::eval {
namespace {

struct Data {
  std::vector<Eigen::MatrixXd> features, faces, clean;
};

// Faces driven by the audio 2 frames earlier and now: y_t = A f_t + B f_{t-2} + c + noise, with
// f_{t-2} clamped at the clip start exactly as the model's edge replication does.
Data LaggedData(int clips, int frames, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1), noise(0, 0.05);
  Eigen::MatrixXd a(3, 2), b(3, 2);
  a << 0.5, -1.0, 0.2, 0.3, 0.0, 0.8;
  b << 1.5, 0.4, -0.7, 0.0, 0.6, -1.2;
  const Eigen::RowVector2d c(10.0, -4.0);
  Data d;
  for (int i = 0; i < clips; ++i) {
    Eigen::MatrixXd f(frames, 3), y(frames, 2);
    for (int t = 0; t < frames; ++t)
      for (int j = 0; j < 3; ++j) f(t, j) = 2.0 * n(rng) + j;  // unstandardised on purpose
    for (int t = 0; t < frames; ++t) y.row(t) = f.row(t) * a + f.row(std::max(t - 2, 0)) * b + c;
    d.clean.push_back(y);
    for (int t = 0; t < frames; ++t)
      for (int j = 0; j < 2; ++j) y(t, j) += noise(rng);
    d.features.push_back(f);
    d.faces.push_back(y);
  }
  return d;
}

TEST(StackContext, ReplicatesEdgeFrames) {
  Eigen::MatrixXd f(3, 1);
  f << 1, 2, 3;
  Eigen::MatrixXd expected(3, 3);
  expected << 1, 1, 2, 1, 2, 3, 2, 3, 3;
  EXPECT_EQ(StackContext(f, 1), expected);
  EXPECT_EQ(StackContext(f, 0), f);
}

TEST(Ridge, CrossValidationPicksTheTrueLagAndRecoversTheMap) {
  const Data train = LaggedData(8, 150, 1);
  const RidgeModel m = RidgeModel::Fit(train.features, train.faces, RidgeOptions{});
  EXPECT_EQ(m.context(), 2);
  EXPECT_EQ(m.candidates().size(), 6u * 8u);
  // Too little context cannot see f_{t-2}: its CV error is far above the chosen one.
  double best = 1e300, k1 = 1e300;
  for (const auto& c : m.candidates()) {
    if (c.context == 1) k1 = std::min(k1, c.cv_mse);
    best = std::min(best, c.cv_mse);
  }
  EXPECT_GT(k1, 10 * best);
  EXPECT_LT(best, 0.05 * 0.05 * 1.2);  // about the noise variance
  const Data test = LaggedData(1, 100, 2);
  const Eigen::MatrixXd pred = m.Predict(test.features[0]);
  const double rmse = std::sqrt((pred - test.clean[0]).squaredNorm() / static_cast<double>(pred.size()));
  EXPECT_LT(rmse, 0.02);
}

TEST(Ridge, IsDeterministic) {
  const Data train = LaggedData(5, 80, 3);
  const RidgeModel a = RidgeModel::Fit(train.features, train.faces, RidgeOptions{});
  const RidgeModel b = RidgeModel::Fit(train.features, train.faces, RidgeOptions{});
  EXPECT_EQ(a.context(), b.context());
  EXPECT_EQ(a.lambda(), b.lambda());
  EXPECT_EQ(a.weights(), b.weights());
  EXPECT_EQ(a.intercept(), b.intercept());
  ASSERT_EQ(a.candidates().size(), b.candidates().size());
  for (std::size_t i = 0; i < a.candidates().size(); ++i)
    EXPECT_EQ(a.candidates()[i].cv_mse, b.candidates()[i].cv_mse);
}

TEST(Ridge, HeavyPenaltyShrinksToTheMeanFace) {
  const Data train = LaggedData(3, 60, 4);
  const RidgeModel m = RidgeModel::FitFixed(train.features, train.faces, 1, 1e9);
  Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(2);
  for (const auto& y : train.faces) mean += y.colwise().sum();
  mean /= 180.0;
  const Eigen::MatrixXd pred = m.Predict(train.features[0]);
  EXPECT_LT((pred.rowwise() - mean).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(m.candidates().empty());
}

TEST(Ridge, ConstantFeatureIsHarmless) {
  // A constant column carries nothing: the fit with it predicts what the fit without it does.
  Data train = LaggedData(4, 60, 5);
  for (auto& f : train.features) f.col(1).setConstant(7.0);
  const RidgeModel m = RidgeModel::FitFixed(train.features, train.faces, 2, 1e-3);
  std::vector<Eigen::MatrixXd> without;
  for (const auto& f : train.features) {
    Eigen::MatrixXd g(f.rows(), f.cols() - 1);
    g << f.leftCols(1), f.rightCols(f.cols() - 2);
    without.push_back(g);
  }
  const RidgeModel w = RidgeModel::FitFixed(without, train.faces, 2, 1e-3);
  const Eigen::MatrixXd p = m.Predict(train.features[0]);
  ASSERT_TRUE(p.allFinite());
  EXPECT_LT((p - w.Predict(without[0])).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Ridge, RejectsBadInput) {
  const Data d = LaggedData(3, 20, 6);
  EXPECT_THROW(RidgeModel::Fit({d.features[0]}, {d.faces[0]}, RidgeOptions{}), Error);  // 1 clip
  EXPECT_THROW(RidgeModel::Fit(d.features, {d.faces[0], d.faces[1]}, RidgeOptions{}), Error);
  EXPECT_THROW(RidgeModel::Fit({d.features[0], d.features[1].topRows(5)}, {d.faces[0], d.faces[1]},
                               RidgeOptions{}),
               Error);
  Data nan = d;
  nan.features[2](3, 0) = std::nan("");
  EXPECT_THROW(RidgeModel::Fit(nan.features, nan.faces, RidgeOptions{}), Error);
  RidgeOptions o;
  o.lambdas = {0.0};
  EXPECT_THROW(o.Validate(), Error);
  o = RidgeOptions{};
  o.contexts = {-1};
  EXPECT_THROW(o.Validate(), Error);
  const RidgeModel m = RidgeModel::FitFixed(d.features, d.faces, 0, 1.0);
  EXPECT_THROW(m.Predict(Eigen::MatrixXd::Zero(4, 2)), Error);
}

}  // namespace
}  // namespace vox::eval
