// FFmpeg input helpers shared by the audio decoder (audio/ffmpeg_source.h) and the video reader
// (video/video_reader.h): reading a file's bytes from memory through a read-only, seekable
// AVIOContext, and probing streams with a frame-size limit. Header-only: the stages that include
// it link libavformat themselves.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

extern "C" {
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/mem.h>
}

#include "core/error.h"

namespace vox::ffmpeg {

// The largest video frame decoded by default, in pixels: 2^26 (8192 x 8192, about 200 MB as BGR),
// twice 8K UHD (docs/limits.md; video::VideoReaderOptions::max_pixels).
inline constexpr std::int64_t kDefaultMaxVideoPixels = std::int64_t{1} << 26;

// avformat_find_stream_info with every stream's probing decoder limited to `max_pixels` a frame
// (AVCodecContext::max_pixels). FFmpeg decodes a frame of each stream to learn its parameters, so a
// header claiming 16383 x 16383 had it allocate and clear 400 MB during the probe, before any of
// our checks (2.5 s for a 2.5 KB WebM, found by fuzz_video).
inline int FindStreamInfo(AVFormatContext* format, std::int64_t max_pixels) {
  std::vector<AVDictionary*> options(format->nb_streams, nullptr);
  for (AVDictionary*& d : options) av_dict_set_int(&d, "max_pixels", max_pixels, 0);
  const int rc = avformat_find_stream_info(format, options.empty() ? nullptr : options.data());
  for (AVDictionary*& d : options) av_dict_free(&d);
  return rc;
}

class FfmpegMemoryInput {
 public:
  // Throws vox::Error naming `name` when FFmpeg cannot allocate the context.
  FfmpegMemoryInput(std::shared_ptr<const std::string> bytes, const std::string& name)
      : bytes_(std::move(bytes)) {
    VOX_ASSERT(bytes_ != nullptr);
    auto* buffer = static_cast<unsigned char*>(av_malloc(kBufferBytes));
    if (buffer != nullptr)
      avio_ = avio_alloc_context(buffer, kBufferBytes, 0, this, &Read, nullptr, &Seek);
    if (avio_ == nullptr) {
      av_free(buffer);
      Fail("{}: out of memory allocating FFmpeg's input", name);
    }
  }
  ~FfmpegMemoryInput() {
    if (avio_ != nullptr) av_freep(&avio_->buffer);
    avio_context_free(&avio_);
  }
  FfmpegMemoryInput(const FfmpegMemoryInput&) = delete;
  FfmpegMemoryInput& operator=(const FfmpegMemoryInput&) = delete;

  // A format context reading from this input, to pass to avformat_open_input (which frees it
  // on failure). This object must outlive the context: FFmpeg does not own custom I/O. Nested
  // opens are refused: a playlist or concat script in the bytes must not make FFmpeg read
  // other files or URLs on our behalf.
  AVFormatContext* NewFormatContext(const std::string& name) {
    AVFormatContext* format = avformat_alloc_context();
    if (format == nullptr) Fail("{}: out of memory allocating FFmpeg's demuxer", name);
    format->pb = avio_;
    format->flags |= AVFMT_FLAG_CUSTOM_IO;
    format->io_open = [](AVFormatContext*, AVIOContext**, const char*, int, AVDictionary**) {
      return AVERROR(EPERM);
    };
    return format;
  }

 private:
  static constexpr int kBufferBytes = 1 << 15;  // what avio's own file reads use

  static int Read(void* self, std::uint8_t* out, int size) {
    auto* in = static_cast<FfmpegMemoryInput*>(self);
    const std::size_t total = in->bytes_->size();
    if (in->pos_ >= total || size <= 0) return AVERROR_EOF;
    const std::size_t n = std::min(static_cast<std::size_t>(size), total - in->pos_);
    std::memcpy(out, in->bytes_->data() + in->pos_, n);
    in->pos_ += n;
    return static_cast<int>(n);
  }
  static std::int64_t Seek(void* self, std::int64_t offset, int whence) {
    auto* in = static_cast<FfmpegMemoryInput*>(self);
    const auto total = static_cast<std::int64_t>(in->bytes_->size());
    whence &= ~AVSEEK_FORCE;
    if (whence == AVSEEK_SIZE) return total;
    const std::int64_t base = whence == SEEK_SET ? 0
                              : whence == SEEK_CUR ? static_cast<std::int64_t>(in->pos_)
                              : whence == SEEK_END ? total
                                                   : -1;
    // Before the start, or past the end (a file's lseek would allow it; reads there would only
    // meet the end, so refusing changes nothing a demuxer can rely on).
    if (base < 0 || offset < -base || offset > total - base) return AVERROR(EINVAL);
    in->pos_ = static_cast<std::size_t>(base + offset);
    return base + offset;
  }

  std::shared_ptr<const std::string> bytes_;
  std::size_t pos_ = 0;
  AVIOContext* avio_ = nullptr;
};

}  // namespace vox::ffmpeg
