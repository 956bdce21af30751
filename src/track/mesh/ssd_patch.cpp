// SSD patch tracker internals: pyramid, template model, one linearisation (algorithms.md §7.1).
#include "track/mesh/ssd_patch.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace vox::track {

void BuildPyramid(const cv::Mat& image, int levels, Pyramid* pyr) {
  VOX_ASSERT((image.type() == CV_8UC1 || image.type() == CV_32FC1) && levels >= 1);
  pyr->levels.resize(levels);
  cv::Mat& base = pyr->levels[0];
  image.convertTo(base, CV_32F);
  cv::GaussianBlur(base, base, cv::Size(3, 3), 0, 0, cv::BORDER_REPLICATE);
  for (int l = 1; l < levels; ++l) cv::pyrDown(pyr->levels[l - 1], pyr->levels[l]);
}

namespace {

// Bilinear samples of a (2r+1)² grid centred on `c`; returns the fraction of grid points whose
// four neighbours lie inside the image (outside ones are clamped to the border).
double SampleGrid(const cv::Mat& img, cv::Point2d c, int r, float* out) {
  const double x0f = std::floor(c.x), y0f = std::floor(c.y);
  const float fx = static_cast<float>(c.x - x0f), fy = static_cast<float>(c.y - y0f);
  const float w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
  const int x0 = static_cast<int>(x0f) - r, y0 = static_cast<int>(y0f) - r;
  const int side = 2 * r + 1;
  if (x0 >= 0 && y0 >= 0 && x0 + side < img.cols && y0 + side < img.rows) {
    for (int j = 0; j < side; ++j) {
      const float* a = img.ptr<float>(y0 + j) + x0;
      const float* b = img.ptr<float>(y0 + j + 1) + x0;
      float* o = out + j * side;
      for (int i = 0; i < side; ++i) o[i] = w00 * a[i] + w01 * a[i + 1] + w10 * b[i] + w11 * b[i + 1];
    }
    return 1.0;
  }
  int inside = 0;
  auto at = [&](int y, int x) {
    return img.at<float>(std::clamp(y, 0, img.rows - 1), std::clamp(x, 0, img.cols - 1));
  };
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const int x = x0 + i, y = y0 + j;
      if (x >= 0 && y >= 0 && x + 1 < img.cols && y + 1 < img.rows) ++inside;
      out[j * side + i] = w00 * at(y, x) + w01 * at(y, x + 1) + w10 * at(y + 1, x) +
                          w11 * at(y + 1, x + 1);
    }
  return static_cast<double>(inside) / (side * side);
}

// The same grid mapped through a 2x2 warp A (offset (i, j) samples c + A (i, j)): a rotated or
// scaled head rotates and scales every patch with it, and a translation-only template would
// then mistake that for a shift of up to |A − I|·r px at the patch edge.
double SampleWarpedGrid(const cv::Mat& img, cv::Point2d c, int r, const cv::Matx22d& a, float* out) {
  const int side = 2 * r + 1;
  // The grid's corners bound it: when all four are inside, no sample needs a bounds check.
  bool all_inside = true;
  for (int su : {-r, r})
    for (int sv : {-r, r}) {
      const double x = c.x + a(0, 0) * su + a(0, 1) * sv, y = c.y + a(1, 0) * su + a(1, 1) * sv;
      all_inside = all_inside && x >= 0 && y >= 0 && x < img.cols - 1 && y < img.rows - 1;
    }
  if (all_inside) {
    for (int j = 0; j < side; ++j) {
      double x = c.x - a(0, 0) * r + a(0, 1) * (j - r), y = c.y - a(1, 0) * r + a(1, 1) * (j - r);
      for (int i = 0; i < side; ++i, x += a(0, 0), y += a(1, 0)) {
        const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);  // x, y >= 0: truncation floors
        const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
        const float* p = img.ptr<float>(y0) + x0;
        const float* q = p + img.step1();
        out[j * side + i] = (1 - fy) * (p[0] + fx * (p[1] - p[0])) + fy * (q[0] + fx * (q[1] - q[0]));
      }
    }
    return 1.0;
  }
  int inside = 0;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const double u = i - r, v = j - r;
      const double x = c.x + a(0, 0) * u + a(0, 1) * v, y = c.y + a(1, 0) * u + a(1, 1) * v;
      const double xf = std::floor(x), yf = std::floor(y);
      const float fx = static_cast<float>(x - xf), fy = static_cast<float>(y - yf);
      int x0 = static_cast<int>(xf), y0 = static_cast<int>(yf);
      if (x0 >= 0 && y0 >= 0 && x0 + 1 < img.cols && y0 + 1 < img.rows) {
        ++inside;
      } else {
        x0 = std::clamp(x0, 0, img.cols - 2);
        y0 = std::clamp(y0, 0, img.rows - 2);
      }
      const float* p = img.ptr<float>(y0) + x0;
      const float* q = img.ptr<float>(y0 + 1) + x0;
      out[j * side + i] = (1 - fx) * (1 - fy) * p[0] + fx * (1 - fy) * p[1] + (1 - fx) * fy * q[0] +
                          fx * fy * q[1];
    }
  return static_cast<double>(inside) / (side * side);
}

bool IsIdentity(const cv::Matx22d& a) {
  return std::abs(a(0, 0) - 1) < 1e-12 && std::abs(a(1, 1) - 1) < 1e-12 && std::abs(a(0, 1)) < 1e-12 &&
         std::abs(a(1, 0)) < 1e-12;
}

}  // namespace

double PatchModel::MinEigenPerPixel() const {
  const double tr = h11 + h22, det = h11 * h22 - h12 * h12;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
  return std::max(0.0, tr / 2 - disc) / n();
}

PatchModel MakePatchModel(const cv::Mat& img, cv::Point2d centre, int radius) {
  PatchModel m;
  m.radius = radius;
  const int side = 2 * radius + 1, big = side + 2;
  std::vector<float> s(big * big);
  SampleGrid(img, centre, radius + 1, s.data());
  m.t.resize(side * side);
  m.gx.resize(side * side);
  m.gy.resize(side * side);
  double mean = 0;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) mean += s[(j + 1) * big + i + 1];
  mean /= side * side;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const int k = j * side + i, c = (j + 1) * big + i + 1;
      m.t[k] = static_cast<float>(s[c] - mean);
      m.gx[k] = 0.5f * (s[c + 1] - s[c - 1]);
      m.gy[k] = 0.5f * (s[c + big] - s[c - big]);
      m.h11 += m.gx[k] * m.gx[k];
      m.h12 += m.gx[k] * m.gy[k];
      m.h22 += m.gy[k] * m.gy[k];
      m.t_energy += m.t[k] * m.t[k];
    }
  return m;
}

PatchFit Linearise(const cv::Mat& img, cv::Point2d centre, const PatchModel& model, double clip,
                   const cv::Matx22d& warp, float* scratch) {
  PatchFit fit;
  const int n = model.n();
  fit.inside = IsIdentity(warp) ? SampleGrid(img, centre, model.radius, scratch)
                                : SampleWarpedGrid(img, centre, model.radius, warp, scratch);
  double mean = 0;
  for (int k = 0; k < n; ++k) mean += scratch[k];
  mean /= n;
  const float fmean = static_cast<float>(mean), fclip = static_cast<float>(clip);
  double bx = 0, by = 0, ii = 0, it = 0;
  for (int k = 0; k < n; ++k) {
    const float iw = scratch[k] - fmean;
    const float e = std::clamp(model.t[k] - iw, -fclip, fclip);
    bx += model.gx[k] * e;
    by += model.gy[k] * e;
    ii += iw * iw;
    it += iw * model.t[k];
  }
  fit.bx = bx;
  fit.by = by;
  const double denom = std::sqrt(ii * model.t_energy);
  fit.ncc = denom > 1e-9 ? it / denom : 0.0;
  return fit;
}

}  // namespace vox::track
