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
  // The stream's length in frames where its header says it, else -1 (for limits checked before
  // decoding; decode_pipeline.h).
  virtual long long frames() const;  // decode_pipeline.cpp: -1
};

// Streams outside these are refused before decoding (docs/limits.md): below 4 kHz no speech
// formants fit under Nyquist (and 1 Hz is a broken header); above 384 kHz no converter
// records; more than 32 channels is not a recording of a voice (ambisonic third order has 16).
inline constexpr int kMinSourceRate = 4000, kMaxSourceRate = 384000, kMaxChannels = 32;

}  // namespace vox::audio
