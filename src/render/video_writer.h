// MP4 output: H.264 video (libx264) with an optional AAC track muxed in sync, written to a
// temporary and renamed into place only by Finish(), so a failed render never leaves a file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include <opencv2/core.hpp>

#include "video/video_reader.h"

namespace vox::render {

// AAC's usual layouts end at 7.1; VideoWriterOptions::audio_channels is at most this.
inline constexpr int kMaxAudioChannels = 8;

struct VideoWriterOptions {
  // Frame size; both even, as yuv420p (what every player decodes) halves chroma both ways.
  int width = 0;
  int height = 0;
  // Output rate, exact (30000/1001 stays NTSC); 25 fps is GRID's and the paper's PAL video.
  Rational fps{25, 1};
  // Rate of the samples given to WriteAudio; 0 writes no audio track. AAC keeps every usual rate
  // (7.35..96 kHz); another goes out at the nearest AAC rate above it (render/audio_encoder.h).
  int audio_rate = 0;
  // Channels of the interleaved samples given to WriteAudio, 1..8 (AAC's usual layouts, mono to
  // 7.1); they keep FFmpeg's default layout for the count.
  int audio_channels = 1;
  // x264 constant-quality factor: 18 is visually transparent for faces yet keeps files small.
  int crf = 18;
  // x264 speed/size trade-off: veryfast encodes several times faster than medium for a few per
  // cent more bytes, which suits review renders.
  std::string preset = "veryfast";
  // Encoder threads; 0 lets x264 pick from the core count (rendering is often the last step).
  int threads = 0;
  // AAC bit rate per channel: 96 kb/s is transparent for speech.
  int audio_bitrate = 96000;
  void Validate() const;
};

class VideoWriter {
 public:
  // Opens the encoders and a temporary beside `path`. Throws vox::Error naming `path` on bad
  // options, a missing folder or a missing encoder.
  VideoWriter(const std::filesystem::path& path, const VideoWriterOptions& options);
  // Without a successful Finish() the temporary is removed and no file appears at `path`.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame (8-bit BGR, exactly width x height); frame i is shown at i / fps.
  void WriteFrame(const cv::Mat& bgr);
  // Appends `frames` frames of options.audio_channels interleaved samples (full scale = 1.0) at
  // options.audio_rate; frame j plays at j / audio_rate, so audio and video start together. Any
  // chunking, before or between frames.
  void WriteAudio(const float* interleaved, size_t frames);
  // The same for a whole number of frames (throws vox::Error naming the file otherwise).
  void WriteAudio(std::span<const float> interleaved);
  // Flushes both encoders, writes the index (at the front, for streaming) and renames the file
  // into place. At least one frame must have been written.
  void Finish();

  int64_t frames_written() const;
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vox::render
