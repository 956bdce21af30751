// Sub-pixel drawing with OpenCV: its line, circle and polygon calls take integer coordinates with
// `shift` fractional bits. Tracked points and plotted curves move by fractions of a pixel and
// would jitter, and antialiased curves look stepped, when rounded to whole pixels; 4 bits
// (1/16 px) is smooth and leaves int coordinates far from overflow at any frame size.
#pragma once

#include <cmath>

#include <opencv2/core/types.hpp>

namespace vox::render {

inline constexpr int kSubpixelShift = 4;
inline constexpr int kSubpixelScale = 1 << kSubpixelShift;  // one pixel in fixed point

// A point in fixed point with kSubpixelShift fractional bits, to the nearest 1/16 px. Scaling by
// a power of two is exact in float and double alike, so every point type rounds the same way.
template <typename T>
cv::Point ToSubpixel(const cv::Point_<T>& p) {
  return {static_cast<int>(std::lround(static_cast<double>(p.x) * kSubpixelScale)),
          static_cast<int>(std::lround(static_cast<double>(p.y) * kSubpixelScale))};
}

}  // namespace vox::render
