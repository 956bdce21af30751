#include "render/head_view.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vox::render {

void HeadViewOptions::Validate() const {
  if (width < 0 || height < 0 || width > 8192 || height > 8192)
    FailOption("3D view: size {}x{} not in 0..8192", width, height);
  if (!(pivot_behind >= 0 && pivot_behind <= 50)) FailOption("3D view: pivot {} not in [0, 50]", pivot_behind);
  if (!(fill >= 0 && fill <= 1)) FailOption("3D view: fill {} not in [0, 1]", fill);
}

HeadView::HeadView(const head::Head& head, const cv::Mat& texture, const HeadViewOptions& options)
    : head_(head),
      texture_(texture),
      options_((options.Validate(), options)),
      raster_(options.width > 0 ? options.width : head.width, options.height > 0 ? options.height : head.height) {
  if (texture.empty() || texture.type() != CV_8UC3) Fail("3D view: the reference image must be 8-bit BGR");
  if (texture.cols < head.width || texture.rows < head.height)
    Fail("3D view: the reference image ({}x{}) is smaller than the head's ({}x{})", texture.cols, texture.rows,
         head.width, head.height);
  const double w = raster_.width(), h = raster_.height();
  if (options_.fill > 0) {
    const auto face = head.rest.topRows(head.face_vertices);
    const Eigen::RowVector3d lo = face.colwise().minCoeff(), hi = face.colwise().maxCoeff();
    zoom_ = options_.fill * std::min(w / (hi(0) - lo(0)), h / (hi(1) - lo(1)));
    offset_x_ = 0.5 * w - zoom_ * 0.5 * (lo(0) + hi(0));
    offset_y_ = 0.5 * h - zoom_ * 0.5 * (lo(1) + hi(1));
  } else {
    zoom_ = std::min(w / head.width, h / head.height);
    offset_x_ = 0.5 * (w - zoom_ * head.width);
    offset_y_ = 0.5 * (h - zoom_ * head.height);
  }
  // The pivot, from the unmoved head so that speech never shifts it: the face's centre across,
  // its furthest depth plus the neck's distance.
  const int n = head.face_vertices;
  pivot_x_ = head.rest.col(0).head(n).mean();
  pivot_z_ = head.rest.col(2).head(n).maxCoeff() + options_.pivot_behind * head.scale;
  const int v = head.vertices();
  texel_.resize(v, 2);
  texel_.col(0) = (head.uv.col(0) * head.width).cast<float>();
  texel_.col(1) = (head.uv.col(1) * head.height).cast<float>();
  screen_.resize(v, 3);
  shade_.assign(static_cast<std::size_t>(v), 1.0f);
  for (int i = head.face_vertices; i < v; ++i)
    shade_[static_cast<std::size_t>(i)] = static_cast<float>(head.cavity_shade(i - head.face_vertices));
}

const cv::Mat& HeadView::Render(const Eigen::MatrixX3d& x, double yaw_degrees) {
  if (x.rows() != head_.vertices()) Fail("3D view: {} vertices, the head has {}", x.rows(), head_.vertices());
  const double cx = pivot_x_, cz = pivot_z_;
  const double a = yaw_degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double dx = x(i, 0) - cx, dz = x(i, 2) - cz;
    const double rx = cx + c * dx + s * dz, rz = cz - s * dx + c * dz;
    screen_(i, 0) = static_cast<float>(offset_x_ + zoom_ * rx);
    screen_(i, 1) = static_cast<float>(offset_y_ + zoom_ * x(i, 1));
    screen_(i, 2) = static_cast<float>(rz);
  }
  raster_.Clear(options_.background);
  raster_.DrawTextured(screen_, texel_, head_.face_triangles, texture_, true);
  raster_.DrawShaded(screen_, shade_, head_.cavity_triangles, options_.interior);
  return raster_.image();
}

}  // namespace vox::render
