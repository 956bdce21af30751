#include "render/plot2d.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "core/error.h"

namespace vox::render {
namespace {

DataBounds UnitSquare() {
  DataBounds b;
  b.Include(-1, -1);
  b.Include(1, 1);
  return b;
}

cv::Vec3b At(const cv::Mat& image, const cv::Point2d& p) {
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
}

bool IsWhite(const cv::Vec3b& v) { return v == cv::Vec3b(255, 255, 255); }

TEST(Plot2d, MappingHasEqualAspectAndYUp) {
  Figure fig(1, 2, 300, 200);
  DataBounds wide;
  wide.Include(0, 0);
  wide.Include(4, 1);
  Panel p = fig.MakePanel(0, 1, wide);
  const cv::Point2d o = p.ToPixel(0, 0), ex = p.ToPixel(1, 0), ey = p.ToPixel(0, 1);
  EXPECT_NEAR(ex.x - o.x, o.y - ey.y, 1e-12);  // one unit is the same length on both axes
  EXPECT_GT(o.y, ey.y);                        // y grows upwards
  EXPECT_NEAR(o.x, 300 + 24, 1e-9);            // second panel, left margin; x is the tight axis
  EXPECT_NEAR(p.pixels_per_unit(), (300 - 48) / 4.0, 1e-12);
}

TEST(Plot2d, DrawingChangesPixelsWhereExpected) {
  Figure fig(2, 2, 200, 200);
  Panel p = fig.MakePanel(1, 0, UnitSquare());
  const cv::Mat& img = fig.image();
  ASSERT_TRUE(IsWhite(At(img, p.ToPixel(0, 0))));
  Eigen::MatrixXd line(2, 2);
  line << -1, -1, 1, 1;
  p.Polyline(line, colors::kRed, 2);
  const cv::Vec3b mid = At(img, p.ToPixel(0, 0));
  EXPECT_GT(mid[2], 150);  // red channel dominates on the diagonal
  EXPECT_LT(mid[1], 150);
  EXPECT_TRUE(IsWhite(At(img, p.ToPixel(0.8, -0.8))));  // off the line

  Eigen::MatrixXd dot(1, 2);
  dot << 0.5, -0.5;
  p.Scatter(dot, colors::kBlue, 3);
  EXPECT_FALSE(IsWhite(At(img, p.ToPixel(0.5, -0.5))));

  // 2-sigma ellipse of an axis-aligned covariance: touches (±2σx, 0) but leaves its centre blank.
  p.CovarianceEllipse({-0.5, 0.5}, (Eigen::Matrix2d() << 0.01, 0, 0, 0.0025).finished(), 2.0,
                      colors::kGreen, 1);
  EXPECT_FALSE(IsWhite(At(img, p.ToPixel(-0.5 + 0.2, 0.5))));
  EXPECT_FALSE(IsWhite(At(img, p.ToPixel(-0.5, 0.5 + 0.1))));
  EXPECT_TRUE(IsWhite(At(img, p.ToPixel(-0.5, 0.5))));

  p.Cross({0.6, 0.6}, colors::kBlack, 5);
  EXPECT_FALSE(IsWhite(At(img, p.ToPixel(0.6, 0.6))));

  // Nothing was drawn into the other panels.
  cv::Mat other = img(cv::Rect(200, 0, 200, 200));
  EXPECT_EQ(cv::countNonZero(cv::Mat(other != 255).reshape(1)), 0);
}

TEST(Plot2d, ArcsArrowsAndTextMarkTheirPanel) {
  Figure fig(1, 1, 240, 240);
  Panel p = fig.MakePanel(0, 0, UnitSquare());
  const auto count_ink = [&] {
    return cv::countNonZero(cv::Mat(fig.image() != 255).reshape(1));
  };
  int before = count_ink();
  p.Title("pos_vel");
  EXPECT_GT(count_ink(), before);
  // The title sits in the top margin.
  EXPECT_GT(cv::countNonZero(cv::Mat(fig.image()(cv::Rect(0, 0, 240, 24)) != 255).reshape(1)), 0);
  before = count_ink();
  p.Arc({-0.8, 0}, {0.8, 0}, 0.25, colors::kGray, 1);
  // The bend is to the left of a→b, i.e. upwards here: the apex is at y = 0.25 · 1.6 / 2.
  EXPECT_FALSE(IsWhite(At(fig.image(), p.ToPixel(0, 0.2))));
  EXPECT_TRUE(IsWhite(At(fig.image(), p.ToPixel(0, -0.2))));
  EXPECT_GT(count_ink(), before);
  before = count_ink();
  p.Arrow({0, -0.5}, {0, -0.9}, colors::kOrange, 1);
  p.Label({-0.9, -0.2}, "s3", colors::kBlack);
  p.Border();
  EXPECT_GT(count_ink(), before);
}

TEST(Plot2d, SavesReadablePng) {
  const auto dir = std::filesystem::temp_directory_path() / "vox_plot2d_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "fig.png";
  std::filesystem::remove(path);
  Figure fig(1, 2, 120, 100);
  Panel p = fig.MakePanel(0, 0, UnitSquare());
  Eigen::MatrixXd pts(3, 2);
  pts << -1, 0, 0, 1, 1, 0;
  p.Polyline(pts, colors::kBlue, 1);
  fig.SavePng(path);
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.size(), fig.image().size());
  EXPECT_EQ(cv::countNonZero(cv::Mat(back != fig.image()).reshape(1)), 0);  // lossless
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos);
  EXPECT_THROW(fig.SavePng(dir / "missing" / "fig.png"), Error);
  EXPECT_THROW(Figure(0, 1, 10, 10), Error);
  EXPECT_THROW(fig.MakePanel(0, 0, DataBounds{}), Error);
}

}  // namespace
}  // namespace vox::render
