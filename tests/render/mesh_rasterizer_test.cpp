// The rasteriser's contracts: shared edges covered exactly once, the nearer fragment wins,
// back faces culled, and a texture mapped onto itself reproduced.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "render/mesh_rasterizer.h"

namespace vox::render {
namespace {

int Covered(const cv::Mat& image) {
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(grey);
}

TEST(MeshRasterizer, TrianglesSharingAnEdgeCoverEachPixelOnce) {
  // A quad split along an irrational-looking diagonal, at sub-pixel corners.
  Eigen::MatrixX3f s(4, 3);
  s << 3.3f, 2.7f, 0, 40.6f, 4.1f, 0, 37.2f, 30.9f, 0, 5.05f, 28.4f, 0;
  const std::vector<std::array<int, 3>> a = {{0, 1, 2}}, b = {{0, 2, 3}}, both = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<float> white(4, 1.0f);
  MeshRasterizer r(48, 36);
  r.Clear({0, 0, 0});
  r.DrawShaded(s, white, a, {255, 255, 255});
  const int na = Covered(r.image());
  r.Clear({0, 0, 0});
  r.DrawShaded(s, white, b, {255, 255, 255});
  const int nb = Covered(r.image());
  r.Clear({0, 0, 0});
  r.DrawShaded(s, white, both, {255, 255, 255});
  EXPECT_EQ(na + nb, Covered(r.image()));  // no pixel twice, none lost
  // The quad's area (shoelace) within its perimeter's worth of pixels.
  const double area = 0.5 * std::abs((40.6 - 3.3) * (30.9 - 2.7) - (4.1 - 2.7) * (37.2 - 3.3)) +
                      0.5 * std::abs((37.2 - 3.3) * (28.4 - 2.7) - (30.9 - 2.7) * (5.05 - 3.3));
  EXPECT_NEAR(na + nb, area, 0.5 * 120);
}

TEST(MeshRasterizer, NearerWinsInEitherOrderAndBackFacesAreCulled) {
  Eigen::MatrixX3f s(6, 3);
  s << 0, 0, 5, 20, 0, 5, 0, 20, 5,  // far
      0, 0, 1, 20, 0, 1, 0, 20, 1;   // near, same place
  const std::vector<float> shade(6, 1.0f);
  const std::vector<std::array<int, 3>> far = {{0, 1, 2}}, near = {{3, 4, 5}};
  for (const bool near_first : {false, true}) {
    MeshRasterizer r(24, 24);
    r.Clear({0, 0, 0});
    r.DrawShaded(s, shade, near_first ? near : far, near_first ? cv::Vec3b(0, 0, 200) : cv::Vec3b(200, 0, 0));
    r.DrawShaded(s, shade, near_first ? far : near, near_first ? cv::Vec3b(200, 0, 0) : cv::Vec3b(0, 0, 200));
    EXPECT_EQ(r.image().at<cv::Vec3b>(4, 4), cv::Vec3b(0, 0, 200)) << near_first;
  }
  // (0,0) (20,0) (0,20) on a y-down screen has a positive signed area: drawn; reversed: culled.
  cv::Mat tex(4, 4, CV_8UC3, cv::Scalar(9, 99, 199));
  Eigen::MatrixX2f uv = Eigen::MatrixX2f::Constant(6, 2, 2.0f);
  MeshRasterizer r(24, 24);
  r.Clear({0, 0, 0});
  r.DrawTextured(s, uv, std::vector<std::array<int, 3>>{{0, 2, 1}}, tex, true);
  EXPECT_EQ(Covered(r.image()), 0);
  r.DrawTextured(s, uv, far, tex, true);
  EXPECT_EQ(r.image().at<cv::Vec3b>(4, 4), cv::Vec3b(9, 99, 199));
}

TEST(MeshRasterizer, ATextureOnItselfIsReproduced) {
  cv::Mat tex(32, 40, CV_8UC3);
  cv::randu(tex, 0, 255);
  cv::GaussianBlur(tex, tex, cv::Size(5, 5), 1.5);
  Eigen::MatrixX3f s(4, 3);
  s << 0, 0, 0, 40, 0, 0, 40, 32, 0, 0, 32, 0;
  Eigen::MatrixX2f uv = s.leftCols<2>();
  MeshRasterizer r(40, 32);
  r.Clear({0, 0, 0});
  r.DrawTextured(s, uv, std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}, tex, false);
  cv::Mat diff;
  cv::absdiff(r.image(), tex, diff);
  double worst;
  cv::minMaxLoc(diff.reshape(1), nullptr, &worst);
  EXPECT_LE(worst, 1.0);  // pixel centres sample texel centres: only rounding
}

}  // namespace
}  // namespace vox::render
