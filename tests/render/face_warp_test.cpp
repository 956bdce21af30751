#include "render/face_warp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace vox::render {
namespace {

// A textured image (smooth gradients) with a bright dot at (60, 50), and a ring of control
// points around the dot plus one on it.
cv::Mat TestImage() {
  cv::Mat img(100, 120, CV_8UC3);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x), static_cast<uchar>(y + 40),
                                          static_cast<uchar>(60 + (x + y) / 4));
  cv::circle(img, cv::Point(60 * 16, 50 * 16), 2 * 16, cv::Scalar(255, 255, 255), cv::FILLED,
             cv::LINE_AA, 4);
  return img;
}

std::vector<cv::Point2f> ControlPoints() {
  std::vector<cv::Point2f> p = {{60, 50}};
  for (int k = 0; k < 6; ++k)
    p.emplace_back(60 + 18 * std::cos(k * CV_PI / 3), 50 + 18 * std::sin(k * CV_PI / 3));
  return p;
}

// Centroid of the near-white pixels (the dot).
cv::Point2d DotCentre(const cv::Mat& img) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
      const double w = std::max(0, v[0] - 200) * (v[1] > 200 && v[2] > 200);
      sx += w * x, sy += w * y, n += w;
    }
  EXPECT_GT(n, 0);
  return {sx / n, sy / n};
}

TEST(FaceWarp, IdentityPointsReproduceTheImage) {
  const cv::Mat img = TestImage();
  const std::vector<cv::Point2f> pts = ControlPoints();
  const FaceWarper warper(img, pts);
  EXPECT_GE(warper.triangles().size(), pts.size());
  const cv::Mat out = warper.Warp(pts);
  ASSERT_EQ(out.size(), img.size());
  cv::Mat diff;
  cv::absdiff(out, img, diff);
  double max_diff = 0;
  cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
  EXPECT_LE(max_diff, 1.0);
}

TEST(FaceWarp, TranslatedPointsMoveTheMarkedFeature) {
  const cv::Mat img = TestImage();
  const std::vector<cv::Point2f> pts = ControlPoints();
  const FaceWarper warper(img, pts);
  const cv::Point2d before = DotCentre(img);
  std::vector<cv::Point2f> moved = pts;
  for (cv::Point2f& p : moved) p += cv::Point2f(4, 3);
  const cv::Mat out = warper.Warp(moved);
  const cv::Point2d after = DotCentre(out);
  EXPECT_NEAR(after.x - before.x, 4.0, 0.3);
  EXPECT_NEAR(after.y - before.y, 3.0, 0.3);
  // The border anchors stay put: the corners are untouched.
  EXPECT_EQ(out.at<cv::Vec3b>(0, 0), img.at<cv::Vec3b>(0, 0));
  EXPECT_EQ(out.at<cv::Vec3b>(99, 119), img.at<cv::Vec3b>(99, 119));
  // Reused scratch gives the same frame.
  cv::Mat again, patch, mask;
  warper.Warp(moved, again, patch, mask);
  warper.Warp(moved, again, patch, mask);
  EXPECT_EQ(cv::norm(again, out, cv::NORM_INF), 0.0);
}

TEST(FaceWarp, OnlyTheCentrePointMovingStretchesLocally) {
  const cv::Mat img = TestImage();
  const std::vector<cv::Point2f> pts = ControlPoints();
  const FaceWarper warper(img, pts);
  std::vector<cv::Point2f> moved = pts;
  moved[0] += cv::Point2f(0, 5);  // the ring stays, the dot drops 5 pixels
  const cv::Point2d after = DotCentre(warper.Warp(moved));
  EXPECT_NEAR(after.x, 60.0, 0.4);
  EXPECT_NEAR(after.y, 55.0, 0.6);
}

TEST(FaceWarp, BadInputIsRefused) {
  const cv::Mat img = TestImage();
  std::vector<cv::Point2f> pts = ControlPoints();
  pts.push_back({130, 10});
  EXPECT_THROW(FaceWarper(img, pts), Error);
  pts = ControlPoints();
  pts.push_back(pts[2]);
  try {
    FaceWarper w(img, pts);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "face warp: point 7 coincides with point 2");
  }
  const FaceWarper warper(img, ControlPoints());
  EXPECT_THROW(warper.Warp(std::vector<cv::Point2f>(3)), Error);
  EXPECT_THROW(FaceWarper(cv::Mat(), ControlPoints()), Error);
}

}  // namespace
}  // namespace vox::render
