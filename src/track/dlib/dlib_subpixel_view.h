// A gray image seen by dlib as if it were `factor` times larger, sampled bilinearly on demand.
// Private to dlib_landmarks.cpp. Why: dlib's shape predictor reads its pixel-pair features at
// integer positions of the image it is given and returns integer part positions, so on a
// 360x288 frame every landmark is quantised to whole pixels (known sub-pixel shifts of a GRID
// frame are followed with 0.64 px RMS error). Giving it the frame magnified 16x makes its
// features bilinear samples and its output 1/16 px steps (0.17 px RMS on the same shifts, the
// predictor's own error; 64x gives no more) — the "predictor on an upsampled crop",
// without allocating and filling a 16x image (256 times the pixels) for a few thousand reads.
//
// dlib's generic image interface (dlib/image_processing/generic_image.h) lets a user type be an
// image by specialising image_traits and const_image_view; the shape predictor only reads
// through const_image_view::operator[] and num_rows / num_columns.
#pragma once

#include <algorithm>

#include <dlib/image_processing/generic_image.h>
#include <opencv2/core.hpp>

namespace vox::track {

struct SubpixelView {
  const cv::Mat* gray = nullptr;  // 8-bit, 1 channel, not owned
  int factor = 1;
  long nr() const { return static_cast<long>(gray->rows) * factor; }
  long nc() const { return static_cast<long>(gray->cols) * factor; }
};

}  // namespace vox::track

namespace dlib {

template <>
struct image_traits<vox::track::SubpixelView> {
  typedef unsigned char pixel_type;
};

template <>
class const_image_view<vox::track::SubpixelView> {
 public:
  typedef unsigned char pixel_type;
  explicit const_image_view(const vox::track::SubpixelView& v)
      : v_(v), inv_(1.0f / static_cast<float>(v.factor)) {}
  long nr() const { return v_.nr(); }
  long nc() const { return v_.nc(); }

  // Virtual pixel (row, col) is the original's ((col + 0.5) / F - 0.5, (row + 0.5) / F - 0.5):
  // pixel centres map to pixel centres.
  struct Row {
    const const_image_view* view;
    float y;
    unsigned char operator[](long col) const {
      return view->Sample((static_cast<float>(col) + 0.5f) * view->inv_ - 0.5f, y);
    }
  };
  Row operator[](long row) const { return Row{this, (static_cast<float>(row) + 0.5f) * inv_ - 0.5f}; }

  unsigned char Sample(float x, float y) const {
    const cv::Mat& g = *v_.gray;
    x = std::clamp(x, 0.0f, static_cast<float>(g.cols - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(g.rows - 1));
    const int x0 = std::min(static_cast<int>(x), std::max(0, g.cols - 2));
    const int y0 = std::min(static_cast<int>(y), std::max(0, g.rows - 2));
    const int x1 = std::min(x0 + 1, g.cols - 1), y1 = std::min(y0 + 1, g.rows - 1);
    const float ax = x - static_cast<float>(x0), ay = y - static_cast<float>(y0);
    const unsigned char* r0 = g.ptr<unsigned char>(y0);
    const unsigned char* r1 = g.ptr<unsigned char>(y1);
    const float v = (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x1]) + ay * ((1 - ax) * r1[x0] + ax * r1[x1]);
    return static_cast<unsigned char>(v + 0.5f);
  }

 private:
  vox::track::SubpixelView v_;
  float inv_;
};

}  // namespace dlib
