// The 3D head of the default model, rendered: frontal at rest it is the reference frame inside
// the face (SSIM), its mouth changes when the lips part and its eyes do not, a turn shows a
// different face, and the frames are exactly reproducible (a golden image, tolerance given).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "face/ibug68_names.h"
#include "head/head_fit.h"
#include "model/voxface_model.h"
#include "render/head_view.h"

namespace vox::render {
namespace {

const model::VoxfaceModel& Model() {
  static const model::VoxfaceModel m = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
  return m;
}
cv::Mat Reference() { return cv::imdecode(Model().reference_png, cv::IMREAD_COLOR); }
const head::Head& Head() {
  static const head::Head h = head::FitHead(Model().face_space.point_names(), Model().reference_points,
                                            Reference().cols, Reference().rows);
  return h;
}
Eigen::RowVectorXd Frame() {
  Eigen::RowVectorXd row(2 * Model().reference_points.rows());
  for (Eigen::Index i = 0; i < Model().reference_points.rows(); ++i) row.segment(2 * i, 2) = Model().reference_points.row(i);
  return row;
}
cv::Mat Render(const Eigen::RowVectorXd& frame, double yaw, HeadViewOptions options = {}) {
  HeadView view(Head(), Reference(), options);
  Eigen::MatrixX3d x;
  Head().Pose(frame, x);
  return view.Render(x, yaw).clone();
}
// Polygon of iBUG points (by index) as a filled mask.
cv::Mat Mask(const std::vector<int>& ibug, cv::Size size) {
  std::vector<cv::Point> poly;
  for (const int i : ibug) poly.emplace_back(cvRound(Model().reference_points(i, 0)), cvRound(Model().reference_points(i, 1)));
  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  cv::fillConvexPoly(mask, poly, 255);
  return mask;
}
cv::Mat FaceMask(cv::Size size) {
  // Inside the jaw contour and the brows: the face the mesh covers.
  std::vector<int> ring;
  for (int i = 0; i <= 16; ++i) ring.push_back(i);
  for (int i = 26; i >= 17; --i) ring.push_back(i);
  return Mask(ring, size);
}

// Mean SSIM (Wang et al. 2004: 11x11 Gaussian window, sigma 1.5, K1 0.01, K2 0.03) of the grey
// images over a mask.
double Ssim(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat x, y;
  cv::cvtColor(a, x, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b, y, cv::COLOR_BGR2GRAY);
  x.convertTo(x, CV_64F);
  y.convertTo(y, CV_64F);
  const auto blur = [](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5);
    return out;
  };
  const cv::Mat mx = blur(x), my = blur(y);
  const cv::Mat sxx = blur(x.mul(x)) - mx.mul(mx), syy = blur(y.mul(y)) - my.mul(my), sxy = blur(x.mul(y)) - mx.mul(my);
  const double c1 = 6.5025, c2 = 58.5225;  // (0.01 * 255)^2, (0.03 * 255)^2
  cv::Mat num = (2 * mx.mul(my) + c1).mul(2 * sxy + c2), den = (mx.mul(mx) + my.mul(my) + c1).mul(sxx + syy + c2);
  return cv::mean(num / den, mask)[0];
}
double MeanDiff(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d, mask);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(HeadView, FrontalAtRestIsTheReferenceInsideTheFace) {
  const cv::Mat ref = Reference(), out = Render(Frame(), 0);
  ASSERT_EQ(out.size(), ref.size());
  const cv::Mat face = FaceMask(ref.size());
  const double ssim = Ssim(out, ref, face), mae = MeanDiff(out, ref, face);
  std::printf("face region: SSIM %.4f, mean abs diff %.2f / 255\n", ssim, mae);
  EXPECT_GE(ssim, 0.8);
  EXPECT_LT(mae, 6.0);
}

TEST(HeadView, TheMouthOpensAndTheEyesStay) {
  Eigen::RowVectorXd open = Frame();
  for (const int i : {5, 6, 7, 8, 9, 10, 11, 55, 56, 57, 58, 59, 65, 66, 67}) open(2 * i + 1) += 10;
  const cv::Mat rest = Render(Frame(), 0), moved = Render(open, 0);
  const cv::Mat mouth = Mask({48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59}, rest.size());
  cv::Mat below;  // the mouth and the 10 px it opens into
  cv::dilate(mouth, below, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 21)));
  const cv::Mat eyes = Mask({36, 37, 38, 39, 40, 41}, rest.size()) | Mask({42, 43, 44, 45, 46, 47}, rest.size());
  const double dm = MeanDiff(rest, moved, below), de = MeanDiff(rest, moved, eyes);
  std::printf("mouth region diff %.2f, eyes %.2f\n", dm, de);
  EXPECT_GT(dm, 10.0);
  EXPECT_LT(de, 0.5);
  // The inside shows: dark pixels appear between the parted lips.
  cv::Mat grey_rest, grey_moved;
  cv::cvtColor(rest, grey_rest, cv::COLOR_BGR2GRAY);
  cv::cvtColor(moved, grey_moved, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero((grey_moved < 45) & below), cv::countNonZero((grey_rest < 45) & below) + 50);
}

TEST(HeadView, ATurnShowsAnotherSideAndNoHoles) {
  HeadViewOptions magenta;  // a background no photo pixel has
  magenta.background = cv::Vec3b(255, 0, 255);
  const cv::Mat front = Render(Frame(), 0), turned = Render(Frame(), 20, magenta);
  const cv::Mat face = FaceMask(front.size());
  EXPECT_GT(MeanDiff(front, turned, face), 5.0);
  // No background pixel inside the turned face's silhouette: fill the silhouette's holes and
  // compare with the covered pixels.
  cv::Mat covered;
  cv::inRange(turned, cv::Scalar(255, 0, 255), cv::Scalar(255, 0, 255), covered);
  covered = 255 - covered;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(covered.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::Mat filled = cv::Mat::zeros(covered.size(), CV_8U);
  cv::drawContours(filled, contours, -1, 255, cv::FILLED);
  EXPECT_LE(cv::countNonZero(filled & ~covered), 2) << "background showing through the head";
}

TEST(HeadView, FramesAreReproducibleGolden) {
  Eigen::RowVectorXd open = Frame();
  for (const int i : {55, 56, 57, 58, 59, 65, 66, 67}) open(2 * i + 1) += 6;
  const cv::Mat out = Render(open, 12);
  EXPECT_EQ(cv::norm(out, Render(open, 12), cv::NORM_INF), 0.0);
  const std::filesystem::path golden = VOX_SOURCE_DIR "/tests/data/head3d/open-yaw12.png";
  if (std::getenv("VOX_UPDATE_GOLDEN")) cv::imwrite(golden.string(), out);
  const cv::Mat want = cv::imread(golden.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(want.empty()) << golden << " missing: run with VOX_UPDATE_GOLDEN=1 and look at it";
  // Tolerance: another compiler's float rounding moves a few edge pixels and texture levels.
  cv::Mat diff;
  cv::absdiff(out, want, diff);
  diff = diff.reshape(1);
  EXPECT_LT(cv::mean(diff)[0], 0.5);
  EXPECT_LT(cv::countNonZero(diff > 24), static_cast<int>(0.002 * diff.total()));
}

}  // namespace
}  // namespace vox::render
