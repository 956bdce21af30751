// FFmpeg input helpers shared by the audio decoder (audio/ffmpeg_source.h) and the video reader
// (video/video_reader.h): reading a file's bytes from memory through a read-only, seekable
// AVIOContext, and probing streams with a frame-size limit. Compiled once (memory_input.cpp, in
// libvoxface), so video decoding in libvoxface_train calls the same code.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

extern "C" {
#include <libavformat/avformat.h>
}

namespace vox::ffmpeg {

// The largest video frame decoded by default, in pixels: 2^26 (8192 x 8192, about 200 MB as BGR),
// twice 8K UHD (docs/limits.md; video::VideoReaderOptions::max_pixels).
inline constexpr std::int64_t kDefaultMaxVideoPixels = std::int64_t{1} << 26;

// avformat_find_stream_info with every stream's probing decoder limited to `max_pixels` a frame
// (AVCodecContext::max_pixels). FFmpeg decodes a frame of each stream to learn its parameters, so a
// header claiming 16383 x 16383 had it allocate and clear 400 MB during the probe, before any of
// our checks (2.5 s for a 2.5 KB WebM, found by fuzz_video).
int FindStreamInfo(AVFormatContext* format, std::int64_t max_pixels);

class FfmpegMemoryInput {
 public:
  // Throws vox::Error naming `name` when FFmpeg cannot allocate the context.
  FfmpegMemoryInput(std::shared_ptr<const std::string> bytes, const std::string& name);
  ~FfmpegMemoryInput();
  FfmpegMemoryInput(const FfmpegMemoryInput&) = delete;
  FfmpegMemoryInput& operator=(const FfmpegMemoryInput&) = delete;

  // A format context reading from this input, to pass to avformat_open_input (which frees it
  // on failure). This object must outlive the context: FFmpeg does not own custom I/O. Nested
  // opens are refused: a playlist or concat script in the bytes must not make FFmpeg read
  // other files or URLs on our behalf.
  AVFormatContext* NewFormatContext(const std::string& name);

 private:
  static constexpr int kBufferBytes = 1 << 15;  // what avio's own file reads use

  static int Read(void* self, std::uint8_t* out, int size);
  static std::int64_t Seek(void* self, std::int64_t offset, int whence);

  std::shared_ptr<const std::string> bytes_;
  std::size_t pos_ = 0;
  AVIOContext* avio_ = nullptr;
};

}  // namespace vox::ffmpeg
