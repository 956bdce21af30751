#include "ffmpeg/memory_input.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

extern "C" {
#include <libavutil/dict.h>
#include <libavutil/error.h>
#include <libavutil/mem.h>
}

#include "core/error.h"

namespace vox::ffmpeg {

int FindStreamInfo(AVFormatContext* format, std::int64_t max_pixels) {
  std::vector<AVDictionary*> options(format->nb_streams, nullptr);
  for (AVDictionary*& d : options) av_dict_set_int(&d, "max_pixels", max_pixels, 0);
  const int rc = avformat_find_stream_info(format, options.empty() ? nullptr : options.data());
  for (AVDictionary*& d : options) av_dict_free(&d);
  return rc;
}

FfmpegMemoryInput::FfmpegMemoryInput(std::shared_ptr<const std::string> bytes, const std::string& name)
    : bytes_(std::move(bytes)) {
  VOX_ASSERT(bytes_ != nullptr);
  auto* buffer = static_cast<unsigned char*>(av_malloc(kBufferBytes));
  if (buffer != nullptr) avio_ = avio_alloc_context(buffer, kBufferBytes, 0, this, &Read, nullptr, &Seek);
  if (avio_ == nullptr) {
    av_free(buffer);
    Fail("{}: out of memory allocating FFmpeg's input", name);
  }
}

FfmpegMemoryInput::~FfmpegMemoryInput() {
  if (avio_ != nullptr) av_freep(&avio_->buffer);
  avio_context_free(&avio_);
}

AVFormatContext* FfmpegMemoryInput::NewFormatContext(const std::string& name) {
  AVFormatContext* format = avformat_alloc_context();
  if (format == nullptr) Fail("{}: out of memory allocating FFmpeg's demuxer", name);
  format->pb = avio_;
  format->flags |= AVFMT_FLAG_CUSTOM_IO;
  format->io_open = [](AVFormatContext*, AVIOContext**, const char*, int, AVDictionary**) {
    return AVERROR(EPERM);
  };
  return format;
}

int FfmpegMemoryInput::Read(void* self, std::uint8_t* out, int size) {
  auto* in = static_cast<FfmpegMemoryInput*>(self);
  const std::size_t total = in->bytes_->size();
  if (in->pos_ >= total || size <= 0) return AVERROR_EOF;
  const std::size_t n = std::min(static_cast<std::size_t>(size), total - in->pos_);
  std::memcpy(out, in->bytes_->data() + in->pos_, n);
  in->pos_ += n;
  return static_cast<int>(n);
}

std::int64_t FfmpegMemoryInput::Seek(void* self, std::int64_t offset, int whence) {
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

}  // namespace vox::ffmpeg
