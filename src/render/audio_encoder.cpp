#include "render/audio_encoder.h"

#include <algorithm>
#include <cmath>

extern "C" {
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
}

#include "core/error.h"

namespace vox::render {
namespace {

// The input rate when the encoder takes it; else the lowest supported rate above it, so no band
// of the input is lost (10 kHz goes out at 11.025 kHz, 47 kHz at 48 kHz); else, above 96 kHz,
// the highest supported one.
int ChooseRate(const AVCodec* codec, int input_rate) {
  if (!codec->supported_samplerates) return input_rate;
  int above = 0, highest = 0;
  for (const int* r = codec->supported_samplerates; *r; ++r) {
    if (*r == input_rate) return input_rate;
    if (*r > input_rate && (above == 0 || *r < above)) above = *r;
    highest = std::max(highest, *r);
  }
  return above != 0 ? above : highest;
}

}  // namespace

AudioEncoder::AudioEncoder(const std::string& name, AVFormatContext* format, int input_rate,
                           int channels, int bitrate)
    : name_(name), input_rate_(input_rate), channels_(channels) {
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_AAC);
  if (!codec) Fail("{}: this FFmpeg has no AAC encoder", name_);
  codec_.reset(avcodec_alloc_context3(codec));
  if (!codec_) Fail("{}: out of memory allocating the AAC encoder", name_);
  const int rate = ChooseRate(codec, input_rate);
  codec_->sample_rate = rate;
  codec_->sample_fmt = AV_SAMPLE_FMT_FLTP;  // the native encoder's only format
  codec_->bit_rate = static_cast<int64_t>(bitrate) * channels;
  codec_->time_base = AVRational{1, rate};
  // The input carries no layout, only a count; FFmpeg's default for it (stereo, 5.1, 7.1, ...)
  // is what its own decoders assume for an unlabelled stream of that many channels.
  av_channel_layout_default(&codec_->ch_layout, channels);
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (int rc = avcodec_open2(codec_.get(), codec, nullptr); rc < 0)
    Fail("{}: cannot open the AAC encoder at {} Hz, {} channels ({})", name_, rate, channels,
         ffmpeg::AvErrorText(rc));

  stream_ = avformat_new_stream(format, nullptr);
  if (!stream_) Fail("{}: cannot add an audio stream", name_);
  stream_->time_base = codec_->time_base;
  if (int rc = avcodec_parameters_from_context(stream_->codecpar, codec_.get()); rc < 0)
    Fail("{}: cannot set audio stream parameters ({})", name_, ffmpeg::AvErrorText(rc));

  if (rate != input_rate) {
    SwrContext* swr = nullptr;
    int rc = swr_alloc_set_opts2(&swr, &codec_->ch_layout, AV_SAMPLE_FMT_FLT, rate,
                                 &codec_->ch_layout, AV_SAMPLE_FMT_FLT, input_rate, 0, nullptr);
    resampler_.reset(swr);
    if (rc < 0 || (rc = swr_init(swr)) < 0)
      Fail("{}: cannot resample audio {} -> {} Hz ({})", name_, input_rate, rate,
           ffmpeg::AvErrorText(rc));
  }

  frame_.reset(av_frame_alloc());
  packet_.reset(av_packet_alloc());
  if (!frame_ || !packet_) Fail("{}: out of memory allocating audio buffers", name_);
  frame_->format = codec_->sample_fmt;
  frame_->sample_rate = rate;
  frame_->nb_samples = codec_->frame_size;
  av_channel_layout_copy(&frame_->ch_layout, &codec_->ch_layout);
  if (int rc = av_frame_get_buffer(frame_.get(), 0); rc < 0)
    Fail("{}: cannot allocate an audio frame ({})", name_, ffmpeg::AvErrorText(rc));
}

void AudioEncoder::Write(const float* interleaved, size_t frames, const PacketSink& sink) {
  const auto ch = static_cast<size_t>(channels_);
  for (size_t i = 0; i < frames * ch; ++i)
    if (!std::isfinite(interleaved[i]))
      Fail("{}: audio sample {} (channel {}) is NaN or Inf", name_,
           frames_in_ + static_cast<int64_t>(i / ch), i % ch);
  frames_in_ += static_cast<int64_t>(frames);
  if (resampler_) {
    // Chunked so that a long clip handed over at once never needs one huge scratch buffer.
    constexpr size_t kChunk = 1 << 14;
    for (size_t start = 0; start < frames; start += kChunk)
      Resample(interleaved + start * ch, static_cast<int>(std::min(kChunk, frames - start)));
  } else {
    pending_.insert(pending_.end(), interleaved, interleaved + frames * ch);
  }
  const size_t frame_floats = static_cast<size_t>(codec_->frame_size) * ch;
  size_t used = 0;
  for (; pending_.size() - used >= frame_floats; used += frame_floats)
    EncodeFrame(pending_.data() + used, codec_->frame_size, sink);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(used));
}

// Appends the resampled `frames` (or, with none, what the resampler still holds) to pending_.
void AudioEncoder::Resample(const float* interleaved, int frames) {
  const auto ch = static_cast<size_t>(channels_);
  // The flush can return a little more than swr_get_out_samples promises for no input.
  const int room = swr_get_out_samples(resampler_.get(), frames) + (interleaved ? 0 : 64);
  resampled_.resize(static_cast<size_t>(room) * ch);
  const uint8_t* src = reinterpret_cast<const uint8_t*>(interleaved);
  uint8_t* dst = reinterpret_cast<uint8_t*>(resampled_.data());
  const int got = interleaved ? swr_convert(resampler_.get(), &dst, room, &src, frames)
                              : swr_convert(resampler_.get(), &dst, room, nullptr, 0);
  if (got < 0) Fail("{}: resampling audio failed ({})", name_, ffmpeg::AvErrorText(got));
  pending_.insert(pending_.end(), resampled_.begin(),
                  resampled_.begin() + static_cast<std::ptrdiff_t>(static_cast<size_t>(got) * ch));
}

void AudioEncoder::Finish(const PacketSink& sink) {
  if (resampler_) Resample(nullptr, 0);
  const auto ch = static_cast<size_t>(channels_);
  const int frame_size = codec_->frame_size;
  const size_t frame_floats = static_cast<size_t>(frame_size) * ch;
  size_t used = 0;
  for (; pending_.size() - used >= frame_floats; used += frame_floats)
    EncodeFrame(pending_.data() + used, frame_size, sink);
  if (size_t rest = pending_.size() - used; rest > 0) {
    // A short last frame keeps the track exactly as long as the input; the native encoder allows
    // it, others get the frame padded with silence.
    bool small_ok = codec_->codec->capabilities & AV_CODEC_CAP_SMALL_LAST_FRAME;
    std::vector<float> last(pending_.begin() + static_cast<std::ptrdiff_t>(used), pending_.end());
    if (!small_ok) last.resize(frame_floats, 0.0f);
    EncodeFrame(last.data(), static_cast<int>(last.size() / ch), sink);
  }
  pending_.clear();
  if (int rc = avcodec_send_frame(codec_.get(), nullptr); rc < 0)
    Fail("{}: flushing the AAC encoder failed ({})", name_, ffmpeg::AvErrorText(rc));
  Drain(sink);
}

void AudioEncoder::EncodeFrame(const float* interleaved, int n, const PacketSink& sink) {
  if (int rc = av_frame_make_writable(frame_.get()); rc < 0)
    Fail("{}: cannot reuse the audio frame ({})", name_, ffmpeg::AvErrorText(rc));
  frame_->nb_samples = n;
  // The encoder wants one plane per channel.
  const auto ch = static_cast<size_t>(channels_);
  for (size_t c = 0; c < ch; ++c) {
    auto* plane = reinterpret_cast<float*>(frame_->extended_data[c]);
    for (size_t i = 0; i < static_cast<size_t>(n); ++i) plane[i] = interleaved[i * ch + c];
  }
  frame_->pts = next_pts_;
  next_pts_ += n;
  if (int rc = avcodec_send_frame(codec_.get(), frame_.get()); rc < 0)
    Fail("{}: AAC encoding failed ({})", name_, ffmpeg::AvErrorText(rc));
  Drain(sink);
}

void AudioEncoder::Drain(const PacketSink& sink) {
  while (true) {
    int rc = avcodec_receive_packet(codec_.get(), packet_.get());
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    if (rc < 0) Fail("{}: AAC encoding failed ({})", name_, ffmpeg::AvErrorText(rc));
    sink(packet_.get(), codec_->time_base);
    av_packet_unref(packet_.get());
  }
}

}  // namespace vox::render
