#include "augment/codec.h"

#include <algorithm>

extern "C" {
#include <libavutil/channel_layout.h>
}

#include "augment/fft_ops.h"
#include "augment/filter_graph.h"
#include "core/error.h"
#include "ffmpeg/handles.h"
#include "ffmpeg/log.h"

namespace vox::augment {
namespace {

bool IsFloat(AVSampleFormat f) { return f == AV_SAMPLE_FMT_FLT || f == AV_SAMPLE_FMT_FLTP; }
bool IsS16(AVSampleFormat f) { return f == AV_SAMPLE_FMT_S16 || f == AV_SAMPLE_FMT_S16P; }

// Mono, so the planar and packed layouts are the same one plane.
AVSampleFormat PickFormat(const AVCodec* codec) {
  if (!codec->sample_fmts) return AV_SAMPLE_FMT_FLT;
  for (const AVSampleFormat* f = codec->sample_fmts; *f != AV_SAMPLE_FMT_NONE; ++f)
    if (IsFloat(*f)) return *f;
  for (const AVSampleFormat* f = codec->sample_fmts; *f != AV_SAMPLE_FMT_NONE; ++f)
    if (IsS16(*f)) return *f;
  return AV_SAMPLE_FMT_NONE;
}

class RoundTrip {
 public:
  RoundTrip(const std::string& encoder, int rate, int bitrate) : name_(encoder) {
    ffmpeg::RouteFfmpegLog();
    ffmpeg::SetFfmpegLogLevel();
    const AVCodec* enc = avcodec_find_encoder_by_name(encoder.c_str());
    if (!enc) Fail("codec round trip: this FFmpeg has no '{}' encoder", encoder);
    const AVSampleFormat format = PickFormat(enc);
    if (format == AV_SAMPLE_FMT_NONE) Fail("codec round trip: '{}' takes neither float nor 16-bit samples", encoder);
    enc_.reset(avcodec_alloc_context3(enc));
    if (!enc_) Fail("codec round trip: out of memory");
    enc_->sample_rate = rate;
    enc_->sample_fmt = format;
    enc_->bit_rate = bitrate;
    enc_->time_base = AVRational{1, rate};
    av_channel_layout_default(&enc_->ch_layout, 1);
    Check(avcodec_open2(enc_.get(), enc, nullptr), "opening the encoder");
    const AVCodec* dec = avcodec_find_decoder(enc->id);
    if (!dec) Fail("codec round trip: this FFmpeg has no decoder for '{}'", encoder);
    dec_.reset(avcodec_alloc_context3(dec));
    if (!dec_) Fail("codec round trip: out of memory");
    dec_->sample_rate = rate;
    dec_->pkt_timebase = AVRational{1, rate};  // the encoder's packets are timed in samples
    av_channel_layout_default(&dec_->ch_layout, 1);
    if (enc_->extradata_size > 0) {  // Opus's header (channel mapping, pre-skip)
      dec_->extradata = static_cast<uint8_t*>(av_mallocz(enc_->extradata_size + AV_INPUT_BUFFER_PADDING_SIZE));
      if (!dec_->extradata) Fail("codec round trip: out of memory");
      std::copy(enc_->extradata, enc_->extradata + enc_->extradata_size, dec_->extradata);
      dec_->extradata_size = enc_->extradata_size;
    }
    Check(avcodec_open2(dec_.get(), dec, nullptr), "opening the decoder");
    frame_.reset(av_frame_alloc());
    packet_.reset(av_packet_alloc());
    if (!frame_ || !packet_) Fail("codec round trip: out of memory");
  }

  int frame_size() const { return enc_->frame_size > 0 ? enc_->frame_size : 1024; }

  void Encode(const float* samples, int count, std::int64_t pts) {
    ffmpeg::FramePtr in(av_frame_alloc());
    if (!in) Fail("codec round trip: out of memory");
    in->format = enc_->sample_fmt;
    in->sample_rate = enc_->sample_rate;
    av_channel_layout_default(&in->ch_layout, 1);
    in->nb_samples = count;
    in->pts = pts;
    Check(av_frame_get_buffer(in.get(), 0), "allocating a frame");
    if (IsFloat(enc_->sample_fmt)) {
      std::copy(samples, samples + count, reinterpret_cast<float*>(in->data[0]));
    } else {
      int16_t* p = reinterpret_cast<int16_t*>(in->data[0]);
      for (int i = 0; i < count; ++i)
        p[i] = static_cast<int16_t>(std::clamp(samples[i] * 32768.0f, -32768.0f, 32767.0f));
    }
    Check(avcodec_send_frame(enc_.get(), in.get()), "encoding");
    Drain();
  }

  void Finish() {
    Check(avcodec_send_frame(enc_.get(), nullptr), "flushing the encoder");
    Drain();
    Check(avcodec_send_packet(dec_.get(), nullptr), "flushing the decoder");
    Receive();
  }

  std::vector<float>& output() { return out_; }
  int output_rate() const { return out_rate_ > 0 ? out_rate_ : enc_->sample_rate; }

 private:
  void Drain() {
    for (;;) {
      const int r = avcodec_receive_packet(enc_.get(), packet_.get());
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      Check(r, "encoding");
      Check(avcodec_send_packet(dec_.get(), packet_.get()), "decoding");
      av_packet_unref(packet_.get());
      Receive();
    }
  }

  void Receive() {
    for (;;) {
      const int r = avcodec_receive_frame(dec_.get(), frame_.get());
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      Check(r, "decoding");
      if (out_rate_ == 0) out_rate_ = frame_->sample_rate;
      if (frame_->sample_rate != out_rate_) Fail("codec round trip: '{}' changed its output rate", name_);
      const AVSampleFormat f = static_cast<AVSampleFormat>(frame_->format);
      if (IsFloat(f)) {
        const float* p = reinterpret_cast<const float*>(frame_->data[0]);
        out_.insert(out_.end(), p, p + frame_->nb_samples);
      } else if (IsS16(f)) {
        const int16_t* p = reinterpret_cast<const int16_t*>(frame_->data[0]);
        for (int i = 0; i < frame_->nb_samples; ++i) out_.push_back(p[i] / 32768.0f);
      } else {
        Fail("codec round trip: '{}' decodes to an unexpected sample format", name_);
      }
      av_frame_unref(frame_.get());
    }
  }

  void Check(int r, const char* what) const {
    if (r < 0) Fail("codec round trip '{}': FFmpeg failed {} ({})", name_, what, ffmpeg::AvErrorText(r));
  }

  std::string name_;
  ffmpeg::CodecContextPtr enc_, dec_;
  ffmpeg::FramePtr frame_;
  ffmpeg::PacketPtr packet_;
  std::vector<float> out_;
  int out_rate_ = 0;  // what the decoder gives (Opus: 48 kHz whatever it encoded)
};

}  // namespace

std::vector<float> CodecRoundTrip(const std::vector<float>& samples, int rate, const std::string& encoder,
                                  int bitrate) {
  RoundTrip codec(encoder, rate, bitrate);
  const int n = codec.frame_size();
  // Whole frames, then a few of silence to push the codec's delay out.
  std::vector<float> padded(samples);
  const std::size_t delay_room = 8 * static_cast<std::size_t>(n);
  padded.resize(((samples.size() + delay_room) / n + 1) * n, 0.0f);
  for (std::size_t i = 0; i < padded.size(); i += n)
    codec.Encode(padded.data() + i, n, static_cast<std::int64_t>(i));
  codec.Finish();
  std::vector<float> y = std::move(codec.output());
  if (codec.output_rate() != rate) y = FilterSamples(y, codec.output_rate(), "aresample=" + std::to_string(rate), rate);
  // The encoder's and decoder's delay (LAME: ~1100 samples; Opus: its pre-skip), found from the
  // signal itself rather than from each codec's bookkeeping.
  const std::size_t lag = BestLag(samples, y, std::min(delay_room, y.size()));
  std::vector<float> out(samples.size(), 0.0f);
  for (std::size_t i = 0; i < out.size() && i + lag < y.size(); ++i) out[i] = y[i + lag];
  return out;
}

}  // namespace vox::augment
