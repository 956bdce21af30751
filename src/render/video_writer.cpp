#include "render/video_writer.h"

#include <optional>

extern "C" {
#include <libavutil/opt.h>
}

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/audio_encoder.h"
#include "ffmpeg/handles.h"
#include "ffmpeg/log.h"

namespace vox::render {

void VideoWriterOptions::Validate() const {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    FailOption("video writer: frame size must be positive and even (yuv420p), got {}x{}", width, height);
  if (fps.num <= 0 || fps.den <= 0 || fps.num > INT32_MAX || fps.den > INT32_MAX)
    FailOption("video writer: frame rate must be a positive fraction, got {}/{}", fps.num, fps.den);
  if (audio_rate < 0 || audio_rate > 384000)
    FailOption("video writer: audio rate must be 0 (none) or a rate up to 384 kHz, got {}", audio_rate);
  if (audio_channels < 1 || audio_channels > kMaxAudioChannels)
    FailOption("video writer: audio channels must be in 1..{} (mono to 7.1), got {}", kMaxAudioChannels,
         audio_channels);
  if (crf < 0 || crf > 51) FailOption("video writer: crf must be in 0..51, got {}", crf);
  if (threads < 0) FailOption("video writer: threads must be >= 0 (0 = automatic), got {}", threads);
  if (audio_bitrate < 8000) FailOption("video writer: audio bit rate must be >= 8000, got {}", audio_bitrate);
}

namespace {

struct OutputFormatDeleter {
  void operator()(AVFormatContext* c) const {
    if (c->pb && !(c->oformat->flags & AVFMT_NOFILE)) avio_closep(&c->pb);
    avformat_free_context(c);
  }
};

}  // namespace

struct VideoWriter::Impl {
  // Declared first so it is destroyed last, after FFmpeg has closed the temporary.
  AtomicFile file;
  std::filesystem::path path;
  std::string name;
  VideoWriterOptions options;
  std::unique_ptr<AVFormatContext, OutputFormatDeleter> format;
  ffmpeg::CodecContextPtr video_codec;
  AVStream* video_stream = nullptr;
  std::optional<AudioEncoder> audio;
  ffmpeg::SwsPtr sws;
  ffmpeg::FramePtr yuv;
  ffmpeg::PacketPtr packet;
  int64_t frames = 0;
  bool finished = false;

  Impl(const std::filesystem::path& out, const VideoWriterOptions& opts)
      : file(out), path(out), name(out.string()), options(opts) {
    file.stream().close();  // FFmpeg writes the temporary through its own handle
    AVFormatContext* raw = nullptr;
    // The temporary's name does not end in .mp4, so the container is named explicitly.
    std::string temp = file.temp_path().string();
    if (int rc = avformat_alloc_output_context2(&raw, nullptr, "mp4", temp.c_str()); rc < 0)
      Fail("{}: cannot set up the mp4 muxer ({})", name, ffmpeg::AvErrorText(rc));
    format.reset(raw);
    OpenVideoEncoder();
    if (options.audio_rate > 0)
      audio.emplace(name, format.get(), options.audio_rate, options.audio_channels,
                    options.audio_bitrate);
    if (int rc = avio_open(&format->pb, temp.c_str(), AVIO_FLAG_WRITE); rc < 0)
      Fail("{}: cannot open for writing ({})", name, ffmpeg::AvErrorText(rc));
    AVDictionary* mux_opts = nullptr;
    av_dict_set(&mux_opts, "movflags", "+faststart", 0);  // index first: plays while downloading
    int rc = avformat_write_header(format.get(), &mux_opts);
    av_dict_free(&mux_opts);
    if (rc < 0) Fail("{}: cannot write the mp4 header ({})", name, ffmpeg::AvErrorText(rc));
  }

  void OpenVideoEncoder() {
    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (!codec) Fail("{}: this FFmpeg has no libx264 H.264 encoder", name);
    video_codec.reset(avcodec_alloc_context3(codec));
    if (!video_codec) Fail("{}: out of memory allocating the H.264 encoder", name);
    AVCodecContext* c = video_codec.get();
    c->width = options.width;
    c->height = options.height;
    c->pix_fmt = AV_PIX_FMT_YUV420P;
    c->framerate = ffmpeg::ToAvRational(options.fps);
    c->time_base = av_inv_q(c->framerate);  // one tick per frame: pts = frame index
    c->thread_count = options.threads;
    // sws converts with BT.601 limited-range coefficients; say so, so players invert the same.
    c->colorspace = AVCOL_SPC_SMPTE170M;
    c->color_primaries = AVCOL_PRI_SMPTE170M;
    c->color_trc = AVCOL_TRC_SMPTE170M;
    c->color_range = AVCOL_RANGE_MPEG;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(c->priv_data, "preset", options.preset.c_str(), 0);
    av_opt_set_int(c->priv_data, "crf", options.crf, 0);
    if (int rc = avcodec_open2(c, codec, nullptr); rc < 0)
      Fail("{}: cannot open libx264 (preset {}) ({})", name, options.preset, ffmpeg::AvErrorText(rc));
    video_stream = avformat_new_stream(format.get(), nullptr);
    if (!video_stream) Fail("{}: cannot add a video stream", name);
    video_stream->time_base = c->time_base;
    video_stream->avg_frame_rate = c->framerate;
    if (int rc = avcodec_parameters_from_context(video_stream->codecpar, c); rc < 0)
      Fail("{}: cannot set video stream parameters ({})", name, ffmpeg::AvErrorText(rc));

    sws.reset(sws_getContext(options.width, options.height, AV_PIX_FMT_BGR24, options.width,
                             options.height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr));
    yuv.reset(av_frame_alloc());
    packet.reset(av_packet_alloc());
    if (!sws || !yuv || !packet) Fail("{}: out of memory allocating video buffers", name);
    yuv->format = AV_PIX_FMT_YUV420P;
    yuv->width = options.width;
    yuv->height = options.height;
    if (int rc = av_frame_get_buffer(yuv.get(), 0); rc < 0)
      Fail("{}: cannot allocate a video frame ({})", name, ffmpeg::AvErrorText(rc));
  }

  // Muxes one packet; the interleaver orders audio and video by time whatever the call order.
  void Mux(AVPacket* p, AVRational codec_tb, AVStream* stream) {
    av_packet_rescale_ts(p, codec_tb, stream->time_base);
    p->stream_index = stream->index;
    if (int rc = av_interleaved_write_frame(format.get(), p); rc < 0)
      Fail("{}: writing failed ({})", name, ffmpeg::AvErrorText(rc));
  }

  void DrainVideo() {
    while (true) {
      int rc = avcodec_receive_packet(video_codec.get(), packet.get());
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      if (rc < 0) Fail("{}: H.264 encoding failed ({})", name, ffmpeg::AvErrorText(rc));
      Mux(packet.get(), video_codec->time_base, video_stream);
    }
  }

  PacketSink AudioSink() {
    return [this](AVPacket* p, AVRational tb) { Mux(p, tb, audio->stream()); };
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, const VideoWriterOptions& options) {
  WithContext(fmt::format("writing {}", path.string()), [&] { options.Validate(); });
  ffmpeg::SetFfmpegLogLevel();
  impl_ = std::make_unique<Impl>(path, options);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::WriteFrame(const cv::Mat& bgr) {
  Impl& s = *impl_;
  if (s.finished) Fail("{}: frame written after Finish()", s.name);
  if (bgr.type() != CV_8UC3)
    Fail("{}: frames must be 8-bit BGR (CV_8UC3), got type {}", s.name, bgr.type());
  if (bgr.cols != s.options.width || bgr.rows != s.options.height)
    Fail("{}: frame {} is {}x{}, the video is {}x{}", s.name, s.frames, bgr.cols, bgr.rows,
         s.options.width, s.options.height);
  if (int rc = av_frame_make_writable(s.yuv.get()); rc < 0)
    Fail("{}: cannot reuse the video frame ({})", s.name, ffmpeg::AvErrorText(rc));
  const uint8_t* src[1] = {bgr.data};
  const int src_stride[1] = {static_cast<int>(bgr.step[0])};
  sws_scale(s.sws.get(), src, src_stride, 0, bgr.rows, s.yuv->data, s.yuv->linesize);
  s.yuv->pts = s.frames++;
  if (int rc = avcodec_send_frame(s.video_codec.get(), s.yuv.get()); rc < 0)
    Fail("{}: H.264 encoding failed ({})", s.name, ffmpeg::AvErrorText(rc));
  s.DrainVideo();
}

void VideoWriter::WriteAudio(const float* interleaved, size_t frames) {
  Impl& s = *impl_;
  if (s.finished) Fail("{}: audio written after Finish()", s.name);
  if (!s.audio) Fail("{}: audio given but the writer was opened without audio_rate", s.name);
  s.audio->Write(interleaved, frames, s.AudioSink());
}

void VideoWriter::WriteAudio(std::span<const float> interleaved) {
  const auto ch = static_cast<size_t>(impl_->options.audio_channels);
  if (interleaved.size() % ch != 0)
    Fail("{}: {} audio samples are not whole frames of {} channels", impl_->name,
         interleaved.size(), ch);
  WriteAudio(interleaved.data(), interleaved.size() / ch);
}

void VideoWriter::Finish() {
  Impl& s = *impl_;
  if (s.finished) return;
  if (s.frames == 0) Fail("{}: no video frames were written", s.name);
  if (int rc = avcodec_send_frame(s.video_codec.get(), nullptr); rc < 0)
    Fail("{}: flushing the H.264 encoder failed ({})", s.name, ffmpeg::AvErrorText(rc));
  s.DrainVideo();
  if (s.audio) s.audio->Finish(s.AudioSink());
  if (int rc = av_write_trailer(s.format.get()); rc < 0)
    Fail("{}: cannot finish the mp4 index ({})", s.name, ffmpeg::AvErrorText(rc));
  if (int rc = avio_closep(&s.format->pb); rc < 0)
    Fail("{}: closing failed ({})", s.name, ffmpeg::AvErrorText(rc));
  s.file.Commit();
  s.finished = true;
}

int64_t VideoWriter::frames_written() const { return impl_->frames; }
const std::filesystem::path& VideoWriter::path() const { return impl_->path; }

}  // namespace vox::render
