// A small 2-D plotting canvas on OpenCV for the figure-eight demonstration (TR-98-20 Figure 4):
// panels in a grid, each with an equal-aspect data→pixel mapping, antialiased scatter points,
// polylines, covariance ellipses, transition arcs, 'x' markers and labels; saved as PNG atomically.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vox::render {

// Colours are OpenCV BGR.
namespace colors {
inline const cv::Scalar kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGray{160, 160, 160};
inline const cv::Scalar kRed{40, 40, 220}, kBlue{200, 90, 30}, kGreen{60, 160, 40};
inline const cv::Scalar kOrange{0, 140, 255};
}  // namespace colors

// Axis-aligned data rectangle; starts empty and grows with Include().
struct DataBounds {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  bool empty = true;
  void Include(double x, double y);
  void Include(const Eigen::MatrixXd& xy);  // rows are points, columns 0 and 1 are x and y
  // Each side widened by `fraction` of the larger extent (so points are not on the border).
  DataBounds Padded(double fraction) const;
};

struct PanelOptions {
  // Pixels kept free inside the panel on every side: room for the title row and so that
  // markers and ellipses on the data border are not clipped.
  int margin = 24;
  // Hershey font scale of labels; 0.45 keeps a ~10 px high label legible in a 400 px panel.
  double font_scale = 0.45;
};

// One subplot: a pixel rectangle of the figure image and a data rectangle mapped into it with
// equal aspect (one data unit is the same number of pixels along x and y), y pointing up.
class Panel {
 public:
  Panel(cv::Mat image, cv::Rect area, const DataBounds& bounds, PanelOptions options = {});

  cv::Point2d ToPixel(double x, double y) const;
  double pixels_per_unit() const { return scale_; }
  const cv::Rect& area() const { return area_; }

  void Scatter(const Eigen::MatrixXd& xy, const cv::Scalar& color, double radius_px = 1.5);
  void Polyline(const Eigen::MatrixXd& xy, const cv::Scalar& color, int thickness = 1);
  // The k-sigma contour of N(mean, cov) (2x2 symmetric PSD), as a closed antialiased polygon.
  void CovarianceEllipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov, double k_sigma,
                         const cv::Scalar& color, int thickness = 1);
  // Straight arrow from a to b (data coordinates).
  void Arrow(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& color,
             int thickness = 1);
  // Quadratic arc from a to b bulging sideways by bend x |b − a| (left of the direction a→b),
  // with an arrow head at b; for HMM transitions.
  void Arc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double bend, const cv::Scalar& color,
           int thickness = 1);
  // An 'x' marker of half-size `half_px` pixels (state means in Figure 4).
  void Cross(const Eigen::Vector2d& p, const cv::Scalar& color, double half_px = 4,
             int thickness = 1);
  // Text whose bottom-left corner is at data point p.
  void Label(const Eigen::Vector2d& p, const std::string& text, const cv::Scalar& color);
  // Centred text in the top margin.
  void Title(const std::string& text, const cv::Scalar& color = colors::kBlack);
  void Border(const cv::Scalar& color = colors::kGray);

 private:
  void Path(const std::vector<cv::Point2d>& points, bool closed, const cv::Scalar& color,
            int thickness);

  cv::Mat image_;  // shares pixels with the figure
  cv::Rect area_;
  PanelOptions options_;
  double scale_ = 1, x_min_ = 0, y_max_ = 0, x_offset_ = 0, y_offset_ = 0;
};

// A rows x cols grid of equal panels on one 8-bit BGR image.
class Figure {
 public:
  Figure(int rows, int cols, int panel_width, int panel_height,
         const cv::Scalar& background = colors::kWhite);
  // Panel (row, col) showing `bounds`.
  Panel MakePanel(int row, int col, const DataBounds& bounds, PanelOptions options = {});
  const cv::Mat& image() const { return image_; }
  void SavePng(const std::filesystem::path& path) const;

 private:
  int rows_, cols_, panel_width_, panel_height_;
  cv::Mat image_;
};

// Encodes as PNG and writes through vox::AtomicFile. Throws vox::Error naming the path.
void SavePng(const cv::Mat& image, const std::filesystem::path& path);

}  // namespace vox::render
