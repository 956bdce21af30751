// Owning handles and error text for the FFmpeg C API, shared by the audio decoder, the video
// reader and the render stage's writers, so that every early return (a thrown vox::Error) frees
// what was allocated, and FFmpeg's error codes read the same everywhere.
#pragma once

#include <memory>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/pixdesc.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

#include "core/rational.h"

namespace vox::ffmpeg {

// av_err2str is a C99 compound-literal macro that C++ rejects; this is the same text.
std::string AvErrorText(int code);  // handles.cpp

struct InputFormatDeleter {
  void operator()(AVFormatContext* c) const { avformat_close_input(&c); }
};
struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsDeleter {
  void operator()(SwsContext* c) const { sws_freeContext(c); }
};
struct SwrDeleter {
  void operator()(SwrContext* c) const { swr_free(&c); }
};

using InputFormatPtr = std::unique_ptr<AVFormatContext, InputFormatDeleter>;
using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using FramePtr = std::unique_ptr<AVFrame, FrameDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;
using SwsPtr = std::unique_ptr<SwsContext, SwsDeleter>;
using SwrPtr = std::unique_ptr<SwrContext, SwrDeleter>;

inline Rational ToRational(AVRational r) { return Rational{r.num, r.den}; }
inline AVRational ToAvRational(const Rational& r) {
  return AVRational{static_cast<int>(r.num), static_cast<int>(r.den)};
}

}  // namespace vox::ffmpeg
