// A small software rasteriser for the 3D head's view (head_view.h): textured and flat-shaded
// triangles with a depth buffer, orthographic (the caller projects). Chosen over EGL/llvmpipe
// for three reasons, measured in bench/RESULTS.md: a frame of the ~900-triangle head costs
// about a millisecond on one core, below what llvmpipe spends in setup and read-back; the
// frames are exactly reproducible (integer coverage, one thread), which golden-image tests
// need; and it needs no GL driver on a headless machine.
//
// Coverage is decided in fixed point (1/16 px) with the top-left rule, so two triangles sharing
// an edge cover each of its pixels exactly once: no cracks, no double blends. Pixel centres are
// at (x + 0.5, y + 0.5). Depth grows away from the camera; the nearer fragment wins.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vox::render {

class MeshRasterizer {
 public:
  MeshRasterizer(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  // Fills the image with `background` (BGR) and the depth buffer with "far".
  void Clear(const cv::Vec3b& background);

  // Triangles of `screen` (V x 3: x, y in pixels, z depth) sampling `texture` (8-bit BGR,
  // bilinear) at `texel` (V x 2, texture pixels). With `cull`, triangles whose signed screen
  // area ((b - a) x (c - a), y down) is not positive are skipped.
  void DrawTextured(const Eigen::MatrixX3f& screen, const Eigen::MatrixX2f& texel,
                    std::span<const std::array<int, 3>> triangles, const cv::Mat& texture, bool cull);
  // Triangles in one colour (BGR) scaled by a per-vertex brightness `shade` (V, 0-1), both sides.
  void DrawShaded(const Eigen::MatrixX3f& screen, std::span<const float> shade,
                  std::span<const std::array<int, 3>> triangles, const cv::Vec3b& colour);

  const cv::Mat& image() const { return image_; }

 private:
  template <typename Shader>
  void Fill(const Eigen::MatrixX3f& screen, const std::array<int, 3>& t, bool cull, Shader&& shade);

  int width_, height_;
  cv::Mat image_;             // CV_8UC3
  std::vector<float> depth_;  // width x height, row-major
};

}  // namespace vox::render
