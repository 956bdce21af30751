// Lip channels of a colour frame and their pyramid around the mouth (lip_channel.h).
#include "track/mesh/lip_channel.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace vox::track {

const char* LipChannelName(LipChannel c) {
  switch (c) {
    case LipChannel::kGray: return "gray";
    case LipChannel::kRedGreen: return "rg";
    case LipChannel::kChromaR: return "r";
    case LipChannel::kLabA: return "lab-a";
  }
  return "?";
}

LipChannel ParseLipChannel(const std::string& name) {
  for (LipChannel c : {LipChannel::kGray, LipChannel::kRedGreen, LipChannel::kChromaR, LipChannel::kLabA})
    if (name == LipChannelName(c)) return c;
  Fail("unknown lip channel '{}' (gray, rg, r, lab-a)", name);
}

bool IsLipPoint(const std::string& name) { return name.rfind("mouth_", 0) == 0 || name.rfind("lip_", 0) == 0; }

namespace {

// sRGB 8-bit to linear light (IEC 61966-2-1), for a*.
const std::array<float, 256>& LinearLut() {
  static const std::array<float, 256> lut = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double v = i / 255.0;
      t[i] = static_cast<float>(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return lut;
}

// CIE's f(t) = t^(1/3) (linear near 0), tabulated on [0, 1.1] (white's X/Xn, Y/Yn are 1) and
// interpolated linearly, in place of two std::cbrt per pixel: the error stays under 0.01 of a*
// (largest at the smallest t on the cube-root branch, h²/8 · f'' · 500).
constexpr int kFSteps = 2048;
constexpr float kFMax = 1.1f;
const std::array<float, kFSteps + 2>& CubeRootLut() {
  static const std::array<float, kFSteps + 2> lut = [] {
    std::array<float, kFSteps + 2> t{};
    for (int i = 0; i <= kFSteps + 1; ++i) {
      const double v = i * double(kFMax) / kFSteps;
      t[i] = static_cast<float>(v > 0.008856 ? std::cbrt(v) : 7.787 * v + 16.0 / 116);
    }
    return t;
  }();
  return lut;
}

float F(float v, const std::array<float, kFSteps + 2>& lut) {
  const float x = std::clamp(v, 0.f, kFMax) * (kFSteps / kFMax);
  const int i = static_cast<int>(x);
  return lut[i] + (x - i) * (lut[i + 1] - lut[i]);
}

}  // namespace

void ComputeLipChannel(const cv::Mat& bgr, const cv::Rect& roi, LipChannel c, cv::Mat* out) {
  VOX_ASSERT(bgr.type() == CV_8UC3 && (roi & cv::Rect(0, 0, bgr.cols, bgr.rows)) == roi);
  out->create(roi.size(), CV_32F);
  const auto& lin = LinearLut();
  const auto& cube = CubeRootLut();
  for (int y = 0; y < roi.height; ++y) {
    const uchar* p = bgr.ptr<uchar>(roi.y + y) + 3 * roi.x;
    float* o = out->ptr<float>(y);
    for (int x = 0; x < roi.width; ++x, p += 3) {
      const float b = p[0], g = p[1], r = p[2];
      // Each maps GRID s1's skin to ~100 and its lips ~60 above (lip_channel.h). The +10 in
      // R/G and r keeps dark pixels (the mouth's interior, 20-40 levels) from amplifying noise.
      switch (c) {
        case LipChannel::kGray:
          o[x] = 0.299f * r + 0.587f * g + 0.114f * b;
          break;
        case LipChannel::kRedGreen:
          o[x] = 100 + 120 * ((r + 10) / (g + 10) - 1.35f);
          break;
        case LipChannel::kChromaR:
          o[x] = 100 + 1200 * ((r + 10) / (r + g + b + 30) - 0.447f);
          break;
        case LipChannel::kLabA: {
          const float lr = lin[p[2]], lg = lin[p[1]], lb = lin[p[0]];
          // sRGB primaries to XYZ over the D65 white's X (OpenCV's constants, as its Lab has).
          const float xx = (0.412453f * lr + 0.357580f * lg + 0.180423f * lb) / 0.950456f;
          const float yy = 0.212671f * lr + 0.715160f * lg + 0.072169f * lb;
          const float a = 500 * (F(xx, cube) - F(yy, cube));
          o[x] = 100 + 3.5f * (a - 14);
          break;
        }
      }
    }
  }
}

void LipChannelPyramid::Reset(cv::Size frame, const std::vector<cv::Point2d>& pts, double margin, int levels) {
  VOX_ASSERT(!pts.empty() && levels >= 1);
  frame_ = frame;
  levels_ = levels;
  const int unit = 1 << (levels - 1);
  double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
  for (const cv::Point2d& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  auto side = [&](double extent, int limit) {
    const int want = (static_cast<int>(std::ceil(extent + 2 * margin)) + unit - 1) / unit * unit;
    return std::min(want, limit / unit * unit);
  };
  roi_ = cv::Rect(0, 0, side(x1 - x0, frame.width), side(y1 - y0, frame.height));
}

void LipChannelPyramid::Build(const cv::Mat& bgr, LipChannel c, const std::vector<cv::Point2d>& pts) {
  VOX_ASSERT(bgr.size() == frame_ && roi_.width > 0);
  const int unit = 1 << (levels_ - 1);
  double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
  for (const cv::Point2d& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  // Centred on the points, inside the frame, origin on the coarsest level's grid. Points gone
  // far off (NaN-free but wild) only clamp the region; their patches then see the frame edge.
  auto place = [&](double centre, int size, int limit) {
    const double want = std::clamp(centre - 0.5 * size, 0.0, double(limit - size));
    return static_cast<int>(std::floor(want / unit)) * unit;
  };
  roi_.x = place(0.5 * (x0 + x1), roi_.width, frame_.width);
  roi_.y = place(0.5 * (y0 + y1), roi_.height, frame_.height);
  origin_ = cv::Point2d(roi_.x, roi_.y);
  ComputeLipChannel(bgr, roi_, c, &base_);
  BuildPyramid(base_, levels_, &pyr_);
}

}  // namespace vox::track
