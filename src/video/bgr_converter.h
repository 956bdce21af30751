// Decoded FFmpeg pictures to the BGR24 and gray images every later stage reads. One converter
// per stream: the swscale context is cached across frames (sws_getCachedContext).
#pragma once

#include <cstddef>
#include <string>

#include <opencv2/core.hpp>

#include "ffmpeg/handles.h"

namespace vox::video {

class BgrConverter {
 public:
  // swscale writes past the last pixel of a packed BGR24 picture: 24 bytes at 360x288 yuv420p on
  // its fast path (found as heap corruption in the GRID tests), 45 bytes for a 1-pixel-wide frame
  // (found by fuzz_video: a 2-pixel-wide stream overran the one spare row the buffer had then
  // and corrupted the heap inside libavcodec), at most 6 bytes on the accurate path
  // (measured over yuv, nv12, gray, rgb and yuyv pictures of 1-600 x 1-40 pixels, FFmpeg 5.1).
  // Every BGR buffer has this much writable memory past its picture, many times that.
  static constexpr std::ptrdiff_t kSlackBytes = 512;

  // Fills *bgr (BGR24, w x h of the frame; a view of a buffer kSlackBytes longer) and *gray,
  // honouring the frame's colour matrix and range as FFmpeg's scale filter does. Reuses either
  // image's buffer only while nobody else holds it, so a frame the caller kept is never
  // overwritten. Throws vox::Error naming `name` for a pixel format swscale cannot read.
  void Convert(const AVFrame& frame, const std::string& name, cv::Mat* bgr, cv::Mat* gray);

 private:
  ffmpeg::SwsPtr sws_;
};

}  // namespace vox::video
