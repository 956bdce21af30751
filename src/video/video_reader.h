// Video input with exact frame timestamps (FFmpeg's libraries), one decoded frame at a time.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "core/rational.h"

namespace vox::video {

struct VideoInfo {
  int width = 0;
  int height = 0;
  Rational fps{0, 1};        // nominal frame rate, e.g. 25/1 or 30000/1001; 0 when unknown
  int64_t frame_count = -1;  // from the container; -1 when unknown
  double duration_s = 0.0;
  bool has_audio = false;
};

struct VideoFrame {
  int64_t index = 0;   // 0-based decode order after sorting by presentation time
  double time_s = 0;   // presentation time of the frame, seconds from the stream start
  cv::Mat bgr;         // 8-bit, 3 channels
  cv::Mat gray;        // 8-bit, 1 channel
};

class VideoReader {
 public:
  virtual ~VideoReader() = default;
  virtual const VideoInfo& info() const = 0;
  virtual const std::string& name() const = 0;
  // Decodes the next frame into `frame`; false at the end. Throws vox::Error on corrupt data
  // that FFmpeg cannot get past.
  //
  // frame->bgr and frame->gray are refilled in place when the caller holds the only reference to
  // them and their size matches, so a loop over one VideoFrame allocates nothing; a Mat the caller
  // kept a copy of (shared refcount) is replaced by a new one instead of being overwritten.
  //
  // Damaged input: packets the decoder rejects are skipped and counted (errors()); a file that
  // ends early (truncated) yields every frame before the damage and then returns false. Only when
  // the stream ends with errors and no frame ever decoded does Next throw. Every frame has the
  // first frame's size: a stream whose frames change size (possible in VP8, H.264 and others)
  // throws, as no consumer here (trackers, overlays) follows a face across a rescaled picture.
  virtual bool Next(VideoFrame* frame) = 0;
  // Number of packets that could not be read or decoded so far (0 for a clean file).
  virtual int64_t errors() const { return 0; }
};

struct VideoReaderOptions {
  // Decoder threads; 0 lets FFmpeg pick one per core. 1 by default: GRID-sized frames (360x288)
  // decode at thousands of frames/s on one core, and the tracker after us is the real cost.
  int threads = 1;
  // Largest frame accepted, in pixels (width x height), checked on the stream's header before
  // decoding and by FFmpeg's decoders on every frame, the stream probe's included
  // (AVCodecContext::max_pixels), so a header claiming 60000 x 60000 fails at once instead of
  // allocating gigabytes. 2^26 (8192 x 8192, about 200 MB as BGR) is twice 8K UHD; no side may
  // exceed kMaxVideoSide either way.
  std::int64_t max_pixels = std::int64_t{1} << 26;  // == ffmpeg::kDefaultMaxVideoPixels (ffmpeg/memory_input.h)
  void Validate() const;
};

// The longest frame side accepted, in pixels: FFmpeg's own encoders stop at 16384 for most codecs.
inline constexpr int kMaxVideoSide = 16384;

// Throws vox::Error naming `path` when it is missing, unreadable, or has no video stream.
std::unique_ptr<VideoReader> OpenVideo(const std::string& path);
std::unique_ptr<VideoReader> OpenVideo(const std::string& path, const VideoReaderOptions& options);
// The same from a file's bytes in memory, through a custom AVIOContext that refuses nested
// opens (ffmpeg/memory_input.h); the reader keeps `bytes` alive, `name` is used in errors.
std::unique_ptr<VideoReader> OpenVideoBytes(std::shared_ptr<const std::string> bytes,
                                            const std::string& name,
                                            const VideoReaderOptions& options = {});

}  // namespace vox::video
