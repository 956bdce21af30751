#include "render/audio_encoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>

extern "C" {
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
}

#include "core/error.h"

namespace vox::render {
namespace {

// When the AAC encoder cannot take the input rate we resample to 48 kHz, the video norm.
constexpr int kFallbackRate = 48000;

bool SupportsRate(const AVCodec* codec, int rate) {
  if (!codec->supported_samplerates) return true;
  for (const int* r = codec->supported_samplerates; *r; ++r)
    if (*r == rate) return true;
  return false;
}

}  // namespace

AudioEncoder::AudioEncoder(const std::string& name, AVFormatContext* format, int input_rate,
                           int bitrate)
    : name_(name), input_rate_(input_rate) {
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_AAC);
  if (!codec) Fail("{}: this FFmpeg has no AAC encoder", name_);
  codec_.reset(avcodec_alloc_context3(codec));
  if (!codec_) Fail("{}: out of memory allocating the AAC encoder", name_);
  const int rate = SupportsRate(codec, input_rate) ? input_rate : kFallbackRate;
  codec_->sample_rate = rate;
  codec_->sample_fmt = AV_SAMPLE_FMT_FLTP;  // the native encoder's only format
  codec_->bit_rate = bitrate;
  codec_->time_base = AVRational{1, rate};
  av_channel_layout_default(&codec_->ch_layout, 1);
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (int rc = avcodec_open2(codec_.get(), codec, nullptr); rc < 0)
    Fail("{}: cannot open the AAC encoder at {} Hz ({})", name_, rate, video::AvErrorText(rc));

  stream_ = avformat_new_stream(format, nullptr);
  if (!stream_) Fail("{}: cannot add an audio stream", name_);
  stream_->time_base = codec_->time_base;
  if (int rc = avcodec_parameters_from_context(stream_->codecpar, codec_.get()); rc < 0)
    Fail("{}: cannot set audio stream parameters ({})", name_, video::AvErrorText(rc));

  if (rate != input_rate) {
    AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
    SwrContext* swr = nullptr;
    int rc = swr_alloc_set_opts2(&swr, &mono, AV_SAMPLE_FMT_FLT, rate, &mono, AV_SAMPLE_FMT_FLT,
                                 input_rate, 0, nullptr);
    resampler_.reset(swr);
    if (rc < 0 || (rc = swr_init(swr)) < 0)
      Fail("{}: cannot resample audio {} -> {} Hz ({})", name_, input_rate, rate, video::AvErrorText(rc));
  }

  frame_.reset(av_frame_alloc());
  packet_.reset(av_packet_alloc());
  if (!frame_ || !packet_) Fail("{}: out of memory allocating audio buffers", name_);
  frame_->format = codec_->sample_fmt;
  frame_->sample_rate = rate;
  frame_->nb_samples = codec_->frame_size;
  av_channel_layout_copy(&frame_->ch_layout, &codec_->ch_layout);
  if (int rc = av_frame_get_buffer(frame_.get(), 0); rc < 0)
    Fail("{}: cannot allocate an audio frame ({})", name_, video::AvErrorText(rc));
}

void AudioEncoder::Write(const float* samples, size_t n, const PacketSink& sink) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(samples[i])) Fail("{}: audio sample {} is NaN or Inf", name_, samples_in_ + i);
  samples_in_ += static_cast<int64_t>(n);
  if (resampler_) {
    // Chunked so that a long clip handed over at once never needs one huge scratch buffer.
    constexpr size_t kChunk = 1 << 14;
    for (size_t start = 0; start < n; start += kChunk) {
      int in = static_cast<int>(std::min(kChunk, n - start));
      resampled_.resize(static_cast<size_t>(swr_get_out_samples(resampler_.get(), in)));
      const uint8_t* src = reinterpret_cast<const uint8_t*>(samples + start);
      uint8_t* dst = reinterpret_cast<uint8_t*>(resampled_.data());
      int got = swr_convert(resampler_.get(), &dst, static_cast<int>(resampled_.size()), &src, in);
      if (got < 0) Fail("{}: resampling audio failed ({})", name_, video::AvErrorText(got));
      pending_.insert(pending_.end(), resampled_.begin(), resampled_.begin() + got);
    }
  } else {
    pending_.insert(pending_.end(), samples, samples + n);
  }
  const size_t frame_size = static_cast<size_t>(codec_->frame_size);
  size_t used = 0;
  for (; pending_.size() - used >= frame_size; used += frame_size)
    EncodeFrame(pending_.data() + used, static_cast<int>(frame_size), sink);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(used));
}

void AudioEncoder::Finish(const PacketSink& sink) {
  if (resampler_) {
    resampled_.resize(static_cast<size_t>(swr_get_out_samples(resampler_.get(), 0)) + 64);
    uint8_t* dst = reinterpret_cast<uint8_t*>(resampled_.data());
    int got = swr_convert(resampler_.get(), &dst, static_cast<int>(resampled_.size()), nullptr, 0);
    if (got > 0) pending_.insert(pending_.end(), resampled_.begin(), resampled_.begin() + got);
  }
  const int frame_size = codec_->frame_size;
  size_t used = 0;
  for (; pending_.size() - used >= static_cast<size_t>(frame_size); used += frame_size)
    EncodeFrame(pending_.data() + used, frame_size, sink);
  if (size_t rest = pending_.size() - used; rest > 0) {
    // A short last frame keeps the track exactly as long as the input; the native encoder allows
    // it, others get the frame padded with silence.
    bool small_ok = codec_->codec->capabilities & AV_CODEC_CAP_SMALL_LAST_FRAME;
    std::vector<float> last(pending_.begin() + static_cast<std::ptrdiff_t>(used), pending_.end());
    if (!small_ok) last.resize(static_cast<size_t>(frame_size), 0.0f);
    EncodeFrame(last.data(), static_cast<int>(last.size()), sink);
  }
  pending_.clear();
  if (int rc = avcodec_send_frame(codec_.get(), nullptr); rc < 0)
    Fail("{}: flushing the AAC encoder failed ({})", name_, video::AvErrorText(rc));
  Drain(sink);
}

void AudioEncoder::EncodeFrame(const float* samples, int n, const PacketSink& sink) {
  if (int rc = av_frame_make_writable(frame_.get()); rc < 0)
    Fail("{}: cannot reuse the audio frame ({})", name_, video::AvErrorText(rc));
  frame_->nb_samples = n;
  // Mono: the planar layout the encoder wants is one contiguous plane of floats.
  std::memcpy(frame_->data[0], samples, static_cast<size_t>(n) * sizeof(float));
  frame_->pts = next_pts_;
  next_pts_ += n;
  if (int rc = avcodec_send_frame(codec_.get(), frame_.get()); rc < 0)
    Fail("{}: AAC encoding failed ({})", name_, video::AvErrorText(rc));
  Drain(sink);
}

void AudioEncoder::Drain(const PacketSink& sink) {
  while (true) {
    int rc = avcodec_receive_packet(codec_.get(), packet_.get());
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    if (rc < 0) Fail("{}: AAC encoding failed ({})", name_, video::AvErrorText(rc));
    sink(packet_.get(), codec_->time_base);
    av_packet_unref(packet_.get());
  }
}

}  // namespace vox::render
