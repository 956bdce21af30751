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

struct VideoWriterOptions {
  // Frame size; both even, as yuv420p (what every player decodes) halves chroma both ways.
  int width = 0;
  int height = 0;
  // Output rate, exact (30000/1001 stays NTSC); 25 fps is GRID's and the paper's PAL video.
  Rational fps{25, 1};
  // Rate of the mono samples given to WriteAudio; 0 writes no audio track. 16 kHz is what the
  // audio stage analyses, and AAC encodes it directly.
  int audio_rate = 0;
  // x264 constant-quality factor: 18 is visually transparent for faces yet keeps files small.
  int crf = 18;
  // x264 speed/size trade-off: veryfast encodes several times faster than medium for a few per
  // cent more bytes, which suits review renders.
  std::string preset = "veryfast";
  // Encoder threads; 0 lets x264 pick from the core count (rendering is often the last step).
  int threads = 0;
  // AAC bit rate for the mono track: 96 kb/s is transparent for speech.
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
  // Appends mono samples (full scale = 1.0) at options.audio_rate; sample j plays at
  // j / audio_rate, so audio and video start together. Any chunking, before or between frames.
  void WriteAudio(const float* samples, size_t n);
  void WriteAudio(std::span<const float> samples) { WriteAudio(samples.data(), samples.size()); }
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
