// The 3D head seen by a camera (TR-98-20 §2.4's "textured low-poly 3D head", the `--view 3d`
// of `voxface animate`): the fitted head (head/head_fit.h) posed for each frame, turned about
// a vertical axis behind the face, and rasterised (mesh_rasterizer.h) orthographically, so at
// yaw 0 the face is where it was in the reference frame and textured by it.
#pragma once

#include <opencv2/core.hpp>

#include "head/head_fit.h"
#include "render/mesh_rasterizer.h"

namespace vox::render {

struct HeadViewOptions {
  // Output size; 0 takes the reference image's.
  int width = 0, height = 0;
  // 0: the reference frame's field of view, scaled to fit the output and centred (at the
  // reference's size, a frontal head is exactly where the frame shows the face). Above 0: the
  // face's box (the unmoved head's) fills this fraction of the output's height (or width),
  // centred: a head alone needs no room for a body.
  double fill = 0;
  // Around the head, which is only a face: a plain dark grey reads as a studio backdrop and
  // shows the silhouette when the head turns (BGR).
  cv::Vec3b background{46, 46, 46};
  // The inside of the mouth when the model's reference gives none (BGR): MouthInterior's default.
  cv::Vec3b interior{38, 30, 64};
  // The turning axis sits this many canonical units (~cm) behind the face's furthest vertex:
  // about where the neck's pivot is, so a turn moves the face sideways as a real head's does.
  double pivot_behind = 3.0;
  void Validate() const;
};

class HeadView {
 public:
  // `texture`: the reference image (8-bit BGR, head.width x head.height).
  HeadView(const head::Head& head, const cv::Mat& texture, const HeadViewOptions& options = {});

  // Renders the head posed at `vertices` (head.vertices() x 3, image frame, from Head::Pose)
  // turned by `yaw_degrees` (positive turns the face toward the image's left). The image stays
  // valid until the next call.
  const cv::Mat& Render(const Eigen::MatrixX3d& vertices, double yaw_degrees);

  int width() const { return raster_.width(); }
  int height() const { return raster_.height(); }
  // Where the reference frame's pixel (x, y) lands in the output at yaw 0 (no motion).
  cv::Point2d ToOutput(double x, double y) const { return {offset_x_ + zoom_ * x, offset_y_ + zoom_ * y}; }

 private:
  const head::Head& head_;
  cv::Mat texture_;
  HeadViewOptions options_;
  MeshRasterizer raster_;
  double zoom_ = 1, offset_x_ = 0, offset_y_ = 0, pivot_x_ = 0, pivot_z_ = 0;
  Eigen::MatrixX2f texel_;
  Eigen::MatrixX3f screen_;
  std::vector<float> shade_;
};

}  // namespace vox::render
