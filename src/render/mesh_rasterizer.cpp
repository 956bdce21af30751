#include "render/mesh_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/error.h"

namespace vox::render {
namespace {

constexpr int kSubBits = 4;  // 1/16 px
constexpr int64_t kSub = 1 << kSubBits;

int64_t Snap(float v) { return static_cast<int64_t>(std::lround(static_cast<double>(v) * kSub)); }

// An edge owns the pixels exactly on it when it runs "up" the screen, or exactly rightward: the
// reversed edge of the neighbouring triangle then never does, so shared pixels go to one.
bool OwnsBoundary(int64_t dx, int64_t dy) { return dy < 0 || (dy == 0 && dx > 0); }

cv::Vec3f Bilinear(const cv::Mat& tex, float u, float v) {
  // Texel centres at integer + 0.5, as pixel centres.
  const float x = std::clamp(u - 0.5f, 0.0f, static_cast<float>(tex.cols - 1));
  const float y = std::clamp(v - 0.5f, 0.0f, static_cast<float>(tex.rows - 1));
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, tex.cols - 1), y1 = std::min(y0 + 1, tex.rows - 1);
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const auto* r0 = tex.ptr<cv::Vec3b>(y0);
  const auto* r1 = tex.ptr<cv::Vec3b>(y1);
  cv::Vec3f out;
  for (int c = 0; c < 3; ++c) {
    const float top = static_cast<float>(r0[x0][c]) + fx * (static_cast<float>(r0[x1][c]) - static_cast<float>(r0[x0][c]));
    const float bottom = static_cast<float>(r1[x0][c]) + fx * (static_cast<float>(r1[x1][c]) - static_cast<float>(r1[x0][c]));
    out[c] = top + fy * (bottom - top);
  }
  return out;
}

uchar ToByte(float v) { return static_cast<uchar>(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace

MeshRasterizer::MeshRasterizer(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    Fail("rasteriser: image size {}x{} not in 1..16384", width, height);
  image_.create(height, width, CV_8UC3);
  depth_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
}

void MeshRasterizer::Clear(const cv::Vec3b& background) {
  image_.setTo(cv::Scalar(background[0], background[1], background[2]));
  std::fill(depth_.begin(), depth_.end(), std::numeric_limits<float>::infinity());
}

template <typename Shader>
void MeshRasterizer::Fill(const Eigen::MatrixX3f& s, const std::array<int, 3>& tri, bool cull, Shader&& shade) {
  std::array<int, 3> t = tri;
  int64_t X[3], Y[3];
  for (int k = 0; k < 3; ++k) {
    X[k] = Snap(s(t[k], 0));
    Y[k] = Snap(s(t[k], 1));
  }
  int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0 || (cull && area < 0)) return;
  if (area < 0) {  // both-sided: make it positive
    std::swap(t[1], t[2]);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area = -area;
  }
  const int64_t min_x = std::max<int64_t>(0, std::min({X[0], X[1], X[2]}) >> kSubBits);
  const int64_t max_x = std::min<int64_t>(width_ - 1, std::max({X[0], X[1], X[2]}) >> kSubBits);
  const int64_t min_y = std::max<int64_t>(0, std::min({Y[0], Y[1], Y[2]}) >> kSubBits);
  const int64_t max_y = std::min<int64_t>(height_ - 1, std::max({Y[0], Y[1], Y[2]}) >> kSubBits);
  if (min_x > max_x || min_y > max_y) return;
  // Edge k runs from vertex k+1 to k+2, opposite vertex k; E_k > 0 inside, and E_k / area is
  // vertex k's barycentric weight.
  int64_t A[3], B[3], row[3];
  const int64_t px = min_x * kSub + kSub / 2, py = min_y * kSub + kSub / 2;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    A[k] = -dy * kSub;  // step in x
    B[k] = dx * kSub;   // step in y
    row[k] = dx * (py - Y[a]) - dy * (px - X[a]) - (OwnsBoundary(dx, dy) ? 0 : 1);
  }
  const float inv = 1.0f / static_cast<float>(area);
  const float z0 = s(t[0], 2), z1 = s(t[1], 2), z2 = s(t[2], 2);
  for (int64_t y = min_y; y <= max_y; ++y) {
    int64_t e0 = row[0], e1 = row[1], e2 = row[2];
    float* depth = depth_.data() + y * width_;
    auto* out = image_.ptr<cv::Vec3b>(static_cast<int>(y));
    for (int64_t x = min_x; x <= max_x; ++x) {
      if ((e0 | e1 | e2) >= 0) {
        const float w0 = static_cast<float>(e0) * inv, w1 = static_cast<float>(e1) * inv;
        const float w2 = 1.0f - w0 - w1;
        const float z = w0 * z0 + w1 * z1 + w2 * z2;
        if (z < depth[x]) {
          depth[x] = z;
          out[x] = shade(w0, w1, w2, t);
        }
      }
      e0 += A[0];
      e1 += A[1];
      e2 += A[2];
    }
    row[0] += B[0];
    row[1] += B[1];
    row[2] += B[2];
  }
}

void MeshRasterizer::DrawTextured(const Eigen::MatrixX3f& screen, const Eigen::MatrixX2f& texel,
                                  std::span<const std::array<int, 3>> triangles, const cv::Mat& texture, bool cull) {
  if (texture.type() != CV_8UC3 || texture.empty()) Fail("rasteriser: the texture must be 8-bit BGR");
  for (const auto& tri : triangles)
    Fill(screen, tri, cull, [&](float w0, float w1, float w2, const std::array<int, 3>& t) {
      const float u = w0 * texel(t[0], 0) + w1 * texel(t[1], 0) + w2 * texel(t[2], 0);
      const float v = w0 * texel(t[0], 1) + w1 * texel(t[1], 1) + w2 * texel(t[2], 1);
      const cv::Vec3f c = Bilinear(texture, u, v);
      return cv::Vec3b(ToByte(c[0]), ToByte(c[1]), ToByte(c[2]));
    });
}

void MeshRasterizer::DrawShaded(const Eigen::MatrixX3f& screen, std::span<const float> shade,
                                std::span<const std::array<int, 3>> triangles, const cv::Vec3b& colour) {
  for (const auto& tri : triangles)
    Fill(screen, tri, false, [&](float w0, float w1, float w2, const std::array<int, 3>& t) {
      const float b = w0 * shade[t[0]] + w1 * shade[t[1]] + w2 * shade[t[2]];
      return cv::Vec3b(ToByte(b * colour[0]), ToByte(b * colour[1]), ToByte(b * colour[2]));
    });
}

}  // namespace vox::render
