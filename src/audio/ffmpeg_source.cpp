#include "audio/ffmpeg_source.h"

#include <algorithm>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/mathematics.h>
#include <libswresample/swresample.h>
}

#include "core/error.h"
#include "core/log.h"
#include "ffmpeg/handles.h"
#include "ffmpeg/log.h"
#include "ffmpeg/memory_input.h"

namespace vox::audio {
namespace {

using ffmpeg::AvErrorText;

class FfmpegDecoder final : public FrameDecoder {
 public:
  // `bytes`: the file's contents in memory, or null to read `path` from disk.
  FfmpegDecoder(std::string path, std::shared_ptr<const std::string> bytes)
      : path_(std::move(path)), bytes_(std::move(bytes)) {}
  ~FfmpegDecoder() override {
    if (corrupt_packets_ > 0)
      LogInfo("{}: skipped {} undecodable audio packet(s)", path_, corrupt_packets_);
  }

  void Open() {
    // FFmpeg's own warnings ("Format flac detected only with low score", "Header missing")
    // repeat what our one-line errors already say. Quieten them only while the level is still
    // FFmpeg's default, so a program that chose a level (e.g. --verbose) keeps it.
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
    ffmpeg::RouteFfmpegLog();
    // The "file:" prefix pins the file protocol, so a name with a colon is never taken for a
    // URL and FFmpeg never opens the network on our behalf. Bytes in memory need no protocol.
    AVFormatContext* raw = nullptr;
    int opened = 0;
    if (bytes_) {
      memory_ = std::make_unique<ffmpeg::FfmpegMemoryInput>(bytes_, path_);
      raw = memory_->NewFormatContext(path_);
      opened = avformat_open_input(&raw, nullptr, nullptr, nullptr);
    } else {
      const std::string url = "file:" + path_;
      opened = avformat_open_input(&raw, url.c_str(), nullptr, nullptr);
    }
    if (opened < 0) Fail("{}: not a readable audio or video file ({})", path_, AvErrorText(opened));
    format_.reset(raw);
    // The probe decodes a frame of every stream, a video's too: limited as the video reader is.
    if (int rc = ffmpeg::FindStreamInfo(format_.get(), ffmpeg::kDefaultMaxVideoPixels); rc < 0)
      Fail("{}: cannot read stream info ({})", path_, AvErrorText(rc));
    const AVCodec* codec = nullptr;
    stream_ = av_find_best_stream(format_.get(), AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
    if (stream_ == AVERROR_STREAM_NOT_FOUND) Fail("{}: no audio track", path_);
    if (stream_ == AVERROR_DECODER_NOT_FOUND || (stream_ >= 0 && codec == nullptr))
      Fail("{}: no decoder installed for its audio codec", path_);
    if (stream_ < 0) Fail("{}: cannot select an audio track ({})", path_, AvErrorText(stream_));
    const AVCodecParameters* par = format_->streams[stream_]->codecpar;
    // Demux only the audio: skipping the video packets roughly halves the work on GRID clips.
    for (unsigned i = 0; i < format_->nb_streams; ++i)
      if (static_cast<int>(i) != stream_) format_->streams[i]->discard = AVDISCARD_ALL;
    codec_.reset(avcodec_alloc_context3(codec));
    if (!codec_) Fail("{}: out of memory allocating a decoder", path_);
    if (int rc = avcodec_parameters_to_context(codec_.get(), par); rc < 0)
      Fail("{}: bad audio parameters ({})", path_, AvErrorText(rc));
    codec_->thread_count = 1;  // single-threaded library; audio decoders gain nothing anyway
    if (int rc = avcodec_open2(codec_.get(), codec, nullptr); rc < 0)
      Fail("{}: cannot open the {} decoder ({})", path_, codec->name, AvErrorText(rc));
    rate_ = codec_->sample_rate;
    channels_ = codec_->ch_layout.nb_channels;
    if (rate_ <= 0 || channels_ <= 0)
      Fail("{}: audio track has no sample rate or channels ({} Hz, {} ch)", path_, rate_,
           channels_);
    packet_.reset(av_packet_alloc());
    frame_.reset(av_frame_alloc());
    if (!packet_ || !frame_) Fail("{}: out of memory allocating FFmpeg buffers", path_);
  }

  int rate() const override { return rate_; }
  int channels() const override { return channels_; }
  // The container's word for the track's length (the stream's duration, else the file's), at
  // the decoder's rate: what progress reports estimate from (an MP3 without a Xing header or a
  // remuxed MP4 may be off by a frame or a percent; never used as a bound). -1 when neither is set.
  long long frames() const override {
    const AVStream* s = format_->streams[stream_];
    if (s->duration > 0 && s->time_base.num > 0 && s->time_base.den > 0)
      return av_rescale_q(s->duration, s->time_base, AVRational{1, rate_});
    if (format_->duration > 0) return av_rescale(format_->duration, rate_, AV_TIME_BASE);
    return -1;
  }

  std::size_t ReadFrames(float* interleaved, std::size_t max_frames) override {
    while (pos_ == pending_.size()) {
      if (!DecodeFrame()) return 0;
    }
    const std::size_t ch = static_cast<std::size_t>(channels_);
    const std::size_t frames = std::min(max_frames, (pending_.size() - pos_) / ch);
    std::copy_n(pending_.begin() + static_cast<std::ptrdiff_t>(pos_), frames * ch, interleaved);
    pos_ += frames * ch;
    return frames;
  }

 private:
  // Decodes the next audio frame into pending_ (interleaved float); false at end of stream.
  bool DecodeFrame() {
    while (true) {
      const int rc = avcodec_receive_frame(codec_.get(), frame_.get());
      if (rc == 0) {
        Convert();
        av_frame_unref(frame_.get());
        return true;
      }
      if (rc == AVERROR_EOF) return false;
      if (Damaged(rc)) {  // see FeedPacket: skip a damaged frame
        ++corrupt_packets_;
        continue;
      }
      if (rc != AVERROR(EAGAIN)) Fail("{}: audio decode failed ({})", path_, AvErrorText(rc));
      FeedPacket();
    }
  }

  // What a decoder returns for damaged data. AVERROR_INVALIDDATA mostly, but FFmpeg's AAC decoder
  // also answers bit errors with EPERM, EINVAL or its own tags (20 random bytes changed in a 2 s
  // AAC file: 5 of 40 copies stopped here before). Only running out of memory is not the data.
  static bool Damaged(int rc) { return rc < 0 && rc != AVERROR(EAGAIN) && rc != AVERROR_EOF && rc != AVERROR(ENOMEM); }

  void FeedPacket() {
    if (draining_) Fail("{}: decoder stalled while draining", path_);
    while (true) {
      const int rc = av_read_frame(format_.get(), packet_.get());
      if (rc == AVERROR_EOF) {
        draining_ = true;
        avcodec_send_packet(codec_.get(), nullptr);  // flush: the decoder returns its tail
        return;
      }
      if (rc < 0) Fail("{}: read failed ({})", path_, AvErrorText(rc));
      const bool ours = packet_->stream_index == stream_;
      const int sent = ours ? avcodec_send_packet(codec_.get(), packet_.get()) : 0;
      av_packet_unref(packet_.get());
      if (!ours) continue;
      // A damaged packet (a bit error in a broadcast capture) costs one frame; players skip it
      // and so do we, reporting the count once when the file is closed.
      if (Damaged(sent)) {
        ++corrupt_packets_;
        continue;
      }
      if (sent < 0) Fail("{}: audio decode failed ({})", path_, AvErrorText(sent));
      return;
    }
  }

  // Converts frame_ to interleaved float at its own rate and layout; swresample handles every
  // FFmpeg sample format (planar or not, 8- to 64-bit).
  void Convert() {
    const AVFrame& f = *frame_;
    if (f.sample_rate != rate_ || f.ch_layout.nb_channels != channels_)
      Fail("{}: audio format changes mid-stream ({} Hz {} ch -> {} Hz {} ch), unsupported",
           path_, rate_, channels_, f.sample_rate, f.ch_layout.nb_channels);
    if (!swr_ || f.format != swr_format_) {
      AVChannelLayout layout{};
      av_channel_layout_copy(&layout, &f.ch_layout);
      if (layout.order == AV_CHANNEL_ORDER_UNSPEC) {
        av_channel_layout_uninit(&layout);
        av_channel_layout_default(&layout, channels_);
      }
      SwrContext* raw = nullptr;
      const int rc = swr_alloc_set_opts2(&raw, &layout, AV_SAMPLE_FMT_FLT, rate_, &layout,
                                         static_cast<AVSampleFormat>(f.format), rate_, 0,
                                         nullptr);
      av_channel_layout_uninit(&layout);
      swr_.reset(raw);
      if (rc < 0 || swr_init(swr_.get()) < 0)
        Fail("{}: cannot convert FFmpeg sample format {}", path_, f.format);
      swr_format_ = f.format;
    }
    pending_.resize(static_cast<std::size_t>(f.nb_samples) * static_cast<std::size_t>(channels_));
    pos_ = 0;
    auto* out = reinterpret_cast<uint8_t*>(pending_.data());
    const int got = swr_convert(swr_.get(), &out, f.nb_samples,
                                const_cast<const uint8_t**>(f.extended_data), f.nb_samples);
    if (got < 0) Fail("{}: sample conversion failed ({})", path_, AvErrorText(got));
    pending_.resize(static_cast<std::size_t>(got) * static_cast<std::size_t>(channels_));
  }

  std::string path_;
  std::shared_ptr<const std::string> bytes_;
  std::unique_ptr<ffmpeg::FfmpegMemoryInput> memory_;  // before format_: it must outlive the demuxer
  ffmpeg::InputFormatPtr format_;
  ffmpeg::CodecContextPtr codec_;
  ffmpeg::PacketPtr packet_;
  ffmpeg::FramePtr frame_;
  ffmpeg::SwrPtr swr_;
  int swr_format_ = -1;
  int stream_ = -1;
  int rate_ = 0;
  int channels_ = 0;
  std::vector<float> pending_;  // one decoded frame (1152 samples for Layer II, 1024 for AAC)
  std::size_t pos_ = 0;
  bool draining_ = false;
  int corrupt_packets_ = 0;
};

}  // namespace

std::unique_ptr<FrameDecoder> OpenFfmpegDecoder(const std::string& path) {
  auto decoder = std::make_unique<FfmpegDecoder>(path, nullptr);
  decoder->Open();
  return decoder;
}

std::unique_ptr<FrameDecoder> OpenFfmpegDecoder(std::shared_ptr<const std::string> bytes,
                                                const std::string& name) {
  VOX_ASSERT(bytes != nullptr);
  auto decoder = std::make_unique<FfmpegDecoder>(name, std::move(bytes));
  decoder->Open();
  return decoder;
}

}  // namespace vox::audio
