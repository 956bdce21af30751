// The format-specific half of an AudioSource: a decoder that yields interleaved float frames at
// the file's own rate and channel count. Downmix and resampling are shared (decode_pipeline.h),
// so every format gets the same mono/16 kHz treatment and the same bounded buffers.
#pragma once

#include <cstddef>
#include <string>

namespace vox::audio {

class FrameDecoder {
 public:
  virtual ~FrameDecoder() = default;
  virtual int rate() const = 0;
  virtual int channels() const = 0;
  // Fills up to `max_frames` frames (max_frames * channels() floats, interleaved, full scale
  // 1.0); returns the number of frames written, 0 only at the end of the stream. Throws
  // vox::Error naming the file on corrupt data.
  virtual std::size_t ReadFrames(float* interleaved, std::size_t max_frames) = 0;
};

}  // namespace vox::audio
