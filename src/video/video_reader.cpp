#include "video/video_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <string_view>

#include "core/error.h"
#include "ffmpeg/memory_input.h"
#include "core/log.h"
#include "video/bgr_converter.h"
#include "ffmpeg/handles.h"
#include "ffmpeg/log.h"

namespace vox::video {

// The audio decoder probes a container's video streams with the same limit.
static_assert(VideoReaderOptions{}.max_pixels == ffmpeg::kDefaultMaxVideoPixels);

void VideoReaderOptions::Validate() const {
  if (threads < 0) FailOption("video reader: threads must be >= 0 (0 = one per core), got {}", threads);
  if (max_pixels < 1 || max_pixels > INT_MAX)
    FailOption("video reader: max_pixels must be in 1..{}, got {}", INT_MAX, max_pixels);
}

namespace {

// A cover image in an audio file is a one-frame "video" stream; it is not a video.
int FindVideoStream(AVFormatContext* format) {
  int best = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  auto usable = [&](int i) {
    return i >= 0 && !(format->streams[i]->disposition & AV_DISPOSITION_ATTACHED_PIC);
  };
  if (usable(best)) return best;
  for (unsigned i = 0; i < format->nb_streams; ++i)
    if (format->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO && usable(static_cast<int>(i)))
      return static_cast<int>(i);
  return -1;
}

class FfmpegVideoReader final : public VideoReader {
 public:
  // `bytes`: the file's contents in memory, or null to read `path` from disk.
  FfmpegVideoReader(std::string path, std::shared_ptr<const std::string> bytes,
                    const VideoReaderOptions& options)
      : path_(std::move(path)) {
    options.Validate();
    ffmpeg::SetFfmpegLogLevel();
    AVFormatContext* raw = nullptr;
    int opened = 0;
    if (bytes) {
      memory_ = std::make_unique<ffmpeg::FfmpegMemoryInput>(std::move(bytes), path_);
      raw = memory_->NewFormatContext(path_);
      opened = avformat_open_input(&raw, nullptr, nullptr, nullptr);
    } else {
      std::error_code ec;
      if (!std::filesystem::exists(path_, ec)) Fail("{}: no such file", path_);
      if (std::filesystem::is_directory(path_, ec)) Fail("{}: is a folder, not a video", path_);
      opened = avformat_open_input(&raw, path_.c_str(), nullptr, nullptr);
    }
    if (opened < 0) Fail("{}: not a readable video ({})", path_, ffmpeg::AvErrorText(opened));
    format_.reset(raw);
    // FFmpeg's "tty" demuxer shows any .txt file as ANSI art; a text file is not a video.
    if (std::string_view(format_->iformat->name) == "tty")
      Fail("{}: looks like a text file, not a video", path_);
    if (int rc = ffmpeg::FindStreamInfo(format_.get(), options.max_pixels); rc < 0)
      Fail("{}: cannot read stream information ({})", path_, ffmpeg::AvErrorText(rc));
    stream_index_ = FindVideoStream(format_.get());
    if (stream_index_ < 0) Fail("{}: has no video stream", path_);
    stream_ = format_->streams[stream_index_];
    for (unsigned i = 0; i < format_->nb_streams; ++i) {
      if (format_->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_AUDIO) info_.has_audio = true;
      // Skipping other streams at the demuxer saves parsing audio we never use.
      if (static_cast<int>(i) != stream_index_) format_->streams[i]->discard = AVDISCARD_ALL;
    }
    CheckFrameSize(stream_->codecpar->width, stream_->codecpar->height, options.max_pixels);
    max_pixels_ = options.max_pixels;
    OpenDecoder(options);
    FillInfo();
    packet_.reset(av_packet_alloc());
    frame_.reset(av_frame_alloc());
    if (!packet_ || !frame_) Fail("{}: out of memory allocating decoder buffers", path_);
  }

  const VideoInfo& info() const override { return info_; }
  const std::string& name() const override { return path_; }
  int64_t errors() const override { return errors_; }

  bool Next(VideoFrame* out) override {
    VOX_ASSERT(out != nullptr);
    while (!finished_) {
      int rc = avcodec_receive_frame(codec_.get(), frame_.get());
      if (rc == 0) {
        Convert(out);
        av_frame_unref(frame_.get());
        return true;
      }
      if (rc == AVERROR_EOF || (rc == AVERROR(EAGAIN) && draining_)) {
        finished_ = true;
        break;
      }
      if (rc != AVERROR(EAGAIN)) {
        ++errors_;  // a damaged picture; the decoder resynchronises at the next one
        LogDebug("{}: skipping undecodable frame ({})", path_, ffmpeg::AvErrorText(rc));
      }
      if (!draining_) Feed();
    }
    if (decoded_ == 0 && errors_ > 0)
      Fail("{}: no decodable video frames ({} damaged packets)", path_, errors_);
    if (errors_ > 0) LogInfo("{}: stopped after {} frames; {} damaged packets", path_, decoded_, errors_);
    return false;
  }

 private:
  void OpenDecoder(const VideoReaderOptions& options) {
    const AVCodec* decoder = avcodec_find_decoder(stream_->codecpar->codec_id);
    if (!decoder)
      Fail("{}: no decoder for video codec {}", path_, avcodec_get_name(stream_->codecpar->codec_id));
    codec_.reset(avcodec_alloc_context3(decoder));
    if (!codec_) Fail("{}: out of memory allocating the decoder", path_);
    if (int rc = avcodec_parameters_to_context(codec_.get(), stream_->codecpar); rc < 0)
      Fail("{}: bad video codec parameters ({})", path_, ffmpeg::AvErrorText(rc));
    codec_->thread_count = options.threads;
    // The decoder refuses (as a damaged packet) any frame above the limit before allocating it.
    codec_->max_pixels = options.max_pixels;
    codec_->pkt_timebase = stream_->time_base;
    if (int rc = avcodec_open2(codec_.get(), decoder, nullptr); rc < 0)
      Fail("{}: cannot open the {} decoder ({})", path_, decoder->name, ffmpeg::AvErrorText(rc));
  }

  // The header's size (0 x 0 when the demuxer does not know it yet) or a decoded frame's.
  void CheckFrameSize(int w, int h, std::int64_t max_pixels) const {
    if (w < 0 || h < 0 || w > kMaxVideoSide || h > kMaxVideoSide ||
        static_cast<std::int64_t>(w) * h > max_pixels)
      Fail("{}: frame size {}x{} is above the limit ({} pixels, {} a side)", path_, w, h,
           max_pixels, kMaxVideoSide);
  }

  void FillInfo() {
    info_.width = stream_->codecpar->width;
    info_.height = stream_->codecpar->height;
    // r_frame_rate / avg_frame_rate as FFmpeg reconciles them; kept exact (30000/1001).
    AVRational rate = av_guess_frame_rate(format_.get(), stream_, nullptr);
    if (rate.num > 0 && rate.den > 0) {
      av_reduce(&rate.num, &rate.den, rate.num, rate.den, INT_MAX);
      info_.fps = ffmpeg::ToRational(rate);
    }
    // The step for frames without a timestamp; 25 fps (PAL, GRID) when the rate is unknown.
    frame_step_s_ = info_.fps.num > 0 ? 1.0 / info_.fps.value() : 0.04;
    if (stream_->nb_frames > 0) info_.frame_count = stream_->nb_frames;
    if (stream_->duration != AV_NOPTS_VALUE)
      info_.duration_s = static_cast<double>(stream_->duration) * av_q2d(stream_->time_base);
    else if (format_->duration != AV_NOPTS_VALUE)
      info_.duration_s = static_cast<double>(format_->duration) / AV_TIME_BASE;
  }

  // Sends the next video packet to the decoder; at the end of the file (or a read error, as in a
  // truncated file) switches to draining the frames the decoder still holds.
  void Feed() {
    while (true) {
      int rc = av_read_frame(format_.get(), packet_.get());
      if (rc < 0) {
        if (rc != AVERROR_EOF) {
          ++errors_;
          LogDebug("{}: read error, treating as end of file ({})", path_, ffmpeg::AvErrorText(rc));
        }
        avcodec_send_packet(codec_.get(), nullptr);
        draining_ = true;
        return;
      }
      if (packet_->stream_index != stream_index_) {
        av_packet_unref(packet_.get());
        continue;
      }
      rc = avcodec_send_packet(codec_.get(), packet_.get());
      av_packet_unref(packet_.get());
      if (rc < 0 && rc != AVERROR(EAGAIN)) {
        ++errors_;
        LogDebug("{}: skipping damaged packet ({})", path_, ffmpeg::AvErrorText(rc));
        continue;
      }
      return;
    }
  }

  void Convert(VideoFrame* out) {
    const int w = frame_->width, h = frame_->height;
    if (w <= 0 || h <= 0) Fail("{}: decoder returned an empty {}x{} frame", path_, w, h);
    CheckFrameSize(w, h, max_pixels_);
    if (decoded_ == 0) {
      first_width_ = w;
      first_height_ = h;
    } else if (w != first_width_ || h != first_height_) {
      Fail("{}: frame size changes mid-stream at frame {} ({}x{} -> {}x{}), unsupported", path_,
           decoded_, first_width_, first_height_, w, h);
    }
    converter_.Convert(*frame_, path_, &out->bgr, &out->gray);

    double t = decoded_ == 0 ? 0.0 : last_time_s_ + frame_step_s_;
    const int64_t pts = frame_->best_effort_timestamp;
    if (pts != AV_NOPTS_VALUE) {
      // The first frame is the origin when it comes before the stream's declared start (a
      // damaged start_time), so that no frame time is negative.
      if (start_pts_ == AV_NOPTS_VALUE)
        start_pts_ = stream_->start_time != AV_NOPTS_VALUE ? std::min(stream_->start_time, pts) : pts;
      // In double: both are file data, and their int64 difference can overflow.
      const double from_start = (static_cast<double>(pts) - static_cast<double>(start_pts_)) *
                                av_q2d(stream_->time_base);
      if (std::isfinite(from_start) && from_start >= 0) t = from_start;
    }
    // A repeated or missing timestamp would break every consumer that interpolates in time.
    if (decoded_ > 0 && !(t > last_time_s_)) t = last_time_s_ + frame_step_s_;
    out->index = decoded_++;
    out->time_s = t;
    last_time_s_ = t;
  }

  std::string path_;
  VideoInfo info_;
  std::unique_ptr<ffmpeg::FfmpegMemoryInput> memory_;  // before format_: it must outlive the demuxer
  ffmpeg::InputFormatPtr format_;
  ffmpeg::CodecContextPtr codec_;
  ffmpeg::PacketPtr packet_;
  ffmpeg::FramePtr frame_;
  BgrConverter converter_;
  AVStream* stream_ = nullptr;
  int stream_index_ = -1;
  int64_t start_pts_ = AV_NOPTS_VALUE;
  double frame_step_s_ = 0.04;
  double last_time_s_ = 0.0;
  int64_t decoded_ = 0;
  int64_t errors_ = 0;
  std::int64_t max_pixels_ = 0;
  int first_width_ = 0, first_height_ = 0;
  bool draining_ = false;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<VideoReader> OpenVideo(const std::string& path) {
  return OpenVideo(path, VideoReaderOptions{});
}

std::unique_ptr<VideoReader> OpenVideo(const std::string& path, const VideoReaderOptions& options) {
  return std::make_unique<FfmpegVideoReader>(path, nullptr, options);
}

std::unique_ptr<VideoReader> OpenVideoBytes(std::shared_ptr<const std::string> bytes,
                                            const std::string& name,
                                            const VideoReaderOptions& options) {
  VOX_ASSERT(bytes != nullptr);
  return std::make_unique<FfmpegVideoReader>(name, std::move(bytes), options);
}

}  // namespace vox::video
