#include "render/plot2d.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/subpixel.h"
#include "video/png.h"

namespace vox::render {
void DataBounds::Include(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  if (empty) {
    x_min = x_max = x;
    y_min = y_max = y;
    empty = false;
    return;
  }
  x_min = std::min(x_min, x);
  x_max = std::max(x_max, x);
  y_min = std::min(y_min, y);
  y_max = std::max(y_max, y);
}

void DataBounds::Include(const Eigen::MatrixXd& xy) {
  VOX_ASSERT(xy.cols() >= 2);
  for (Eigen::Index r = 0; r < xy.rows(); ++r) Include(xy(r, 0), xy(r, 1));
}

DataBounds DataBounds::Padded(double fraction) const {
  DataBounds b = *this;
  const double pad = fraction * std::max(x_max - x_min, y_max - y_min);
  b.x_min -= pad;
  b.x_max += pad;
  b.y_min -= pad;
  b.y_max += pad;
  return b;
}

Panel::Panel(cv::Mat image, cv::Rect area, const DataBounds& bounds, PanelOptions options)
    : image_(image(area)), area_(area), options_(options) {
  VOX_ASSERT(!bounds.empty && area.width > 2 * options.margin && area.height > 2 * options.margin);
  const double dx = std::max(bounds.x_max - bounds.x_min, 1e-12);
  const double dy = std::max(bounds.y_max - bounds.y_min, 1e-12);
  const double w = area.width - 2.0 * options.margin, h = area.height - 2.0 * options.margin;
  // Equal aspect: the tighter axis sets the scale and the other is centred.
  scale_ = std::min(w / dx, h / dy);
  x_min_ = bounds.x_min;
  y_max_ = bounds.y_max;
  x_offset_ = options.margin + (w - dx * scale_) / 2;
  y_offset_ = options.margin + (h - dy * scale_) / 2;
}

cv::Point2d Panel::ToPixel(double x, double y) const {
  return {area_.x + x_offset_ + (x - x_min_) * scale_, area_.y + y_offset_ + (y_max_ - y) * scale_};
}

void Panel::Path(const std::vector<cv::Point2d>& points, bool closed, const cv::Scalar& color,
                 int thickness) {
  std::vector<cv::Point> fixed;
  fixed.reserve(points.size());
  for (const auto& p : points) fixed.push_back(ToSubpixel(p - cv::Point2d(area_.x, area_.y)));
  if (fixed.size() >= 2) cv::polylines(image_, fixed, closed, color, thickness, cv::LINE_AA, kSubpixelShift);
}

void Panel::Scatter(const Eigen::MatrixXd& xy, const cv::Scalar& color, double radius_px) {
  VOX_ASSERT(xy.cols() >= 2);
  for (Eigen::Index r = 0; r < xy.rows(); ++r) {
    const cv::Point2d p = ToPixel(xy(r, 0), xy(r, 1)) - cv::Point2d(area_.x, area_.y);
    cv::circle(image_, ToSubpixel(p), static_cast<int>(std::lround(radius_px * kSubpixelScale)), color,
               cv::FILLED, cv::LINE_AA, kSubpixelShift);
  }
}

void Panel::Polyline(const Eigen::MatrixXd& xy, const cv::Scalar& color, int thickness) {
  VOX_ASSERT(xy.cols() >= 2);
  std::vector<cv::Point2d> points;
  for (Eigen::Index r = 0; r < xy.rows(); ++r) points.push_back(ToPixel(xy(r, 0), xy(r, 1)));
  Path(points, false, color, thickness);
}

void Panel::CovarianceEllipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov,
                              double k_sigma, const cv::Scalar& color, int thickness) {
  // Contour mean + k V Λ^{1/2} [cos θ, sin θ]; drawn in data space so the y flip is exact.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (cov + cov.transpose()));
  const Eigen::Matrix2d axes =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * k_sigma;
  constexpr int kSegments = 72;  // < 1 px deviation from the true conic for radii below ~200 px
  std::vector<cv::Point2d> points;
  for (int i = 0; i < kSegments; ++i) {
    const double th = 2 * M_PI * i / kSegments;
    const Eigen::Vector2d q = mean + axes * Eigen::Vector2d(std::cos(th), std::sin(th));
    points.push_back(ToPixel(q.x(), q.y()));
  }
  Path(points, true, color, thickness);
}

void Panel::Arrow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& color,
                  int thickness) {
  const cv::Point2d o(area_.x, area_.y);
  const cv::Point2d pa = ToPixel(a.x(), a.y()) - o, pb = ToPixel(b.x(), b.y()) - o;
  const double len = cv::norm(pb - pa);
  if (len <= 0) return;
  // An 8 px head whatever the arrow's length.
  cv::arrowedLine(image_, ToSubpixel(pa), ToSubpixel(pb), color, thickness, cv::LINE_AA, kSubpixelShift,
                  std::min(0.5, 8.0 / len));
}

void Panel::Arc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double bend,
                const cv::Scalar& color, int thickness) {
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d control = 0.5 * (a + b) + bend * Eigen::Vector2d(-d.y(), d.x());
  constexpr int kSegments = 24;
  std::vector<cv::Point2d> points;
  for (int i = 0; i <= kSegments; ++i) {
    const double s = static_cast<double>(i) / kSegments;
    const Eigen::Vector2d q = (1 - s) * (1 - s) * a + 2 * s * (1 - s) * control + s * s * b;
    points.push_back(ToPixel(q.x(), q.y()));
  }
  Path(points, false, color, thickness);
  // Head along the tangent at b, which points from the control point to b.
  const cv::Point2d tip = points.back();
  const cv::Point2d from = ToPixel(control.x(), control.y());
  const double len = cv::norm(tip - from);
  if (len <= 0) return;
  const cv::Point2d u = (tip - from) * (1.0 / len), n(-u.y, u.x);
  const double head = 6.0;
  Path({tip - head * u + 0.5 * head * n, tip, tip - head * u - 0.5 * head * n}, false, color,
       thickness);
}

void Panel::Cross(const Eigen::Vector2d& p, const cv::Scalar& color, double half_px,
                  int thickness) {
  const cv::Point2d c = ToPixel(p.x(), p.y());
  Path({c + cv::Point2d(-half_px, -half_px), c + cv::Point2d(half_px, half_px)}, false, color,
       thickness);
  Path({c + cv::Point2d(-half_px, half_px), c + cv::Point2d(half_px, -half_px)}, false, color,
       thickness);
}

void Panel::Label(const Eigen::Vector2d& p, const std::string& text, const cv::Scalar& color) {
  const cv::Point2d q = ToPixel(p.x(), p.y()) - cv::Point2d(area_.x, area_.y);
  cv::putText(image_, text, cv::Point(static_cast<int>(q.x), static_cast<int>(q.y)),
              cv::FONT_HERSHEY_SIMPLEX, options_.font_scale, color, 1, cv::LINE_AA);
}

void Panel::Title(const std::string& text, const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size size =
      cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, options_.font_scale, 1, &baseline);
  const int x = std::max(0, (area_.width - size.width) / 2);
  const int y = std::max(size.height, (options_.margin + size.height) / 2);
  cv::putText(image_, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, options_.font_scale, color,
              1, cv::LINE_AA);
}

void Panel::Border(const cv::Scalar& color) {
  cv::rectangle(image_, cv::Rect(0, 0, area_.width, area_.height), color, 1);
}

Figure::Figure(int rows, int cols, int panel_width, int panel_height, const cv::Scalar& background)
    : rows_(rows), cols_(cols), panel_width_(panel_width), panel_height_(panel_height) {
  if (rows < 1 || cols < 1 || panel_width < 1 || panel_height < 1)
    Fail("plot: figure needs at least one panel of positive size, got {}x{} of {}x{} px", rows,
         cols, panel_width, panel_height);
  image_ = cv::Mat(rows * panel_height, cols * panel_width, CV_8UC3, background);
}

Panel Figure::MakePanel(int row, int col, const DataBounds& bounds, PanelOptions options) {
  VOX_ASSERT(row >= 0 && row < rows_ && col >= 0 && col < cols_);
  if (bounds.empty) Fail("plot: panel ({}, {}) has no data to set its axes", row, col);
  return Panel(image_, cv::Rect(col * panel_width_, row * panel_height_, panel_width_, panel_height_),
               bounds, options);
}

void Figure::SavePng(const std::filesystem::path& path) const { render::SavePng(image_, path); }

void SavePng(const cv::Mat& image, const std::filesystem::path& path) {
  if (image.empty()) Fail("{}: cannot save an empty image", path.string());
  const std::vector<uint8_t> png = WithContext(path.string(), [&] { return video::EncodePng(image); });
  AtomicFile file(path);
  file.stream().write(reinterpret_cast<const char*>(png.data()),
                      static_cast<std::streamsize>(png.size()));
  file.Commit();
}

}  // namespace vox::render
