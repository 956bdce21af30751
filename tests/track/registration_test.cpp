// Similarity fitting (Umeyama) and track registration: known transforms are recovered.
#include <gtest/gtest.h>

#include <cmath>

#include "track/registration.h"
#include "track/tracks.h"

namespace vox::track {
namespace {

TEST(Registration, RecoversAKnownSimilarity) {
  Similarity truth{1.13, 0.21, -7.5, 12.25};
  std::vector<cv::Point2d> from = {{10, 20}, {40, 22}, {25, 60}, {30, 35}}, to;
  for (const auto& p : from) to.push_back(truth.Apply(p));
  const Similarity s = FitSimilarity(from, to, {1, 1, 1, 1}, Similarity{});
  EXPECT_NEAR(s.scale, truth.scale, 1e-12);
  EXPECT_NEAR(s.angle, truth.angle, 1e-12);
  EXPECT_NEAR(s.tx, truth.tx, 1e-9);
  EXPECT_NEAR(s.ty, truth.ty, 1e-9);
  const cv::Point2d q = s.ApplyInverse(s.Apply({3, 4}));
  EXPECT_NEAR(q.x, 3, 1e-12);
  EXPECT_NEAR(q.y, 4, 1e-12);
}

TEST(Registration, ZeroWeightDropsAnOutlierAndTooFewKeepsFallback) {
  Similarity truth{0.9, -0.1, 3, 4};
  std::vector<cv::Point2d> from = {{0, 0}, {10, 0}, {0, 10}, {50, 50}}, to;
  for (const auto& p : from) to.push_back(truth.Apply(p));
  to[3] += cv::Point2d(30, -20);  // a lost point
  const Similarity s = FitSimilarity(from, to, {1, 1, 1, 0}, Similarity{});
  EXPECT_NEAR(s.scale, 0.9, 1e-12);
  const Similarity fallback{2, 0, 0, 0};
  EXPECT_EQ(FitSimilarity(from, to, {1, 0, 0, 0}, fallback).scale, 2) << "one point: no pose";
}

TEST(Registration, TracksOfARigidlyMovingShapeRegisterToFrameZero) {
  Tracks tr;
  tr.names = {"a", "b", "c", "d"};
  tr.Resize(3, 4);
  const std::vector<cv::Point2d> shape = {{0, 0}, {20, 0}, {0, 30}, {10, 12}};
  for (int t = 0; t < 3; ++t) {
    const Similarity s{1 + 0.05 * t, 0.1 * t, 5.0 * t, -3.0 * t};
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d p = s.Apply(shape[k]);
      tr.x(t, k) = p.x;
      tr.y(t, k) = p.y;
      tr.conf(t, k) = 1;
    }
  }
  RegisterTracks({0, 1, 2}, &tr);
  for (int t = 0; t < 3; ++t)
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(tr.rx(t, k), shape[k].x, 1e-9);
      EXPECT_NEAR(tr.ry(t, k), shape[k].y, 1e-9);
    }
  EXPECT_NEAR(tr.head[2].angle, 0.2, 1e-12);
}

}  // namespace
}  // namespace vox::track
