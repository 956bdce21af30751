// Live audio inputs (include/voxface/live.hpp AudioInput): raw PCM read from stdin with read(2),
// which returns what the pipe holds instead of waiting for a full buffer as stdio would (a
// frame must not wait for the next 16 KiB); files and capture devices through FFmpeg
// (libavformat, libavdevice for "alsa:", "pulse:", "lavfi:" ...), converted to interleaved
// float at their own rate and channel count (the Stream resamples), optionally paced to real time.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavdevice/avdevice.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/error.h>
#include <libswresample/swresample.h>
}

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstring>
#include <thread>

#include "voxface/live.hpp"

namespace voxface::live {
namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// libavdevice, opened the first time a capture device is named. Linked, it would load its ~40
// shared libraries (PulseAudio, SDL, X11, libdc1394, OpenAL ...) into every voxface process at
// start-up, where the dynamic loader's symbol lookups are most of what `voxface` costs before it
// does any work; only `live --input DEVICE:...` needs them. Three functions are called: the
// devices register themselves with libavformat, which opens them.
struct LibAvDevice {
  decltype(&avdevice_register_all) register_all = nullptr;
  decltype(&av_input_audio_device_next) audio_device_next = nullptr;
  decltype(&av_input_video_device_next) video_device_next = nullptr;
};

const LibAvDevice& AvDevice(const std::string& spec) {
  // A throw leaves the static unset, so the next call tries again.
  static const LibAvDevice loaded = [&] {
    const char* soname = "libavdevice.so." AV_STRINGIFY(LIBAVDEVICE_VERSION_MAJOR);
    void* handle = dlopen(soname, RTLD_NOW | RTLD_LOCAL);  // never closed: FFmpeg keeps its devices
    if (!handle)
      throw Error(spec + ": capture devices need FFmpeg's " + soname + " (" + dlerror() + ")");
    LibAvDevice av;
    av.register_all = reinterpret_cast<decltype(av.register_all)>(dlsym(handle, "avdevice_register_all"));
    av.audio_device_next = reinterpret_cast<decltype(av.audio_device_next)>(dlsym(handle, "av_input_audio_device_next"));
    av.video_device_next = reinterpret_cast<decltype(av.video_device_next)>(dlsym(handle, "av_input_video_device_next"));
    if (!av.register_all || !av.audio_device_next || !av.video_device_next)
      throw Error(spec + ": " + soname + " lacks the functions this build was compiled against");
    av.register_all();
    return av;
  }();
  return loaded;
}

class RawPcmInput final : public AudioInput {
 public:
  explicit RawPcmInput(const PcmFormat& f) : format_(f), name_("<stdin>") {
    if (f.sample_rate < 1 || f.sample_rate > 384000)
      throw UsageError("--rate: " + std::to_string(f.sample_rate) + " Hz is outside 1..384000");
    if (f.channels < 1 || f.channels > 64) throw UsageError("--channels: " + std::to_string(f.channels) + " is outside 1..64");
    bytes_per_frame_ = (f.encoding == PcmFormat::Encoding::kS16le ? 2 : 4) * f.channels;
  }
  int sample_rate() const override { return format_.sample_rate; }
  int channels() const override { return format_.channels; }
  const std::string& name() const override { return name_; }

  std::size_t Read(float* out, std::size_t max_frames) override {
    const std::size_t want = max_frames * static_cast<std::size_t>(bytes_per_frame_);
    // At least one whole frame, then whatever else has arrived.
    while (pending_.size() < static_cast<std::size_t>(bytes_per_frame_) && !ended_) Fill(want);
    const std::size_t frames = std::min(max_frames, pending_.size() / static_cast<std::size_t>(bytes_per_frame_));
    const std::size_t samples = frames * static_cast<std::size_t>(format_.channels);
    for (std::size_t i = 0; i < samples; ++i) {
      if (format_.encoding == PcmFormat::Encoding::kS16le) {
        const auto lo = static_cast<unsigned char>(pending_[2 * i]), hi = static_cast<unsigned char>(pending_[2 * i + 1]);
        out[i] = static_cast<float>(static_cast<std::int16_t>(lo | (hi << 8))) / 32768.0f;
      } else {
        std::uint32_t bits = 0;
        for (int b = 3; b >= 0; --b) bits = (bits << 8) | static_cast<unsigned char>(pending_[4 * i + static_cast<std::size_t>(b)]);
        float v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) throw Error(name_ + ": sample " + std::to_string(read_ + i) + " is not a finite number");
        out[i] = v;
      }
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(frames * bytes_per_frame_));
    read_ += samples;
    return frames;  // at the end a partial frame stays behind, dropped
  }

 private:
  void Fill(std::size_t want) {
    char block[1 << 14];
    const ssize_t n = ::read(STDIN_FILENO, block, std::min(want, sizeof block));
    if (n > 0) pending_.insert(pending_.end(), block, block + n);
    else if (n == 0) ended_ = true;
    else if (errno != EINTR) throw Error(name_ + ": " + std::strerror(errno));
  }

  PcmFormat format_;
  std::string name_;
  int bytes_per_frame_ = 2;
  std::vector<char> pending_;
  std::size_t read_ = 0;
  bool ended_ = false;
};

// A file or capture device through FFmpeg: its first audio stream, as interleaved float.
class FfmpegInput final : public AudioInput {
 public:
  FfmpegInput(const std::string& spec, const std::string& device, const std::string& url, bool realtime)
      : name_(spec), realtime_(realtime) {
    try {
      Open(device, url);
    } catch (...) {
      Release();  // no destructor runs for a constructor that throws
      throw;
    }
  }
  ~FfmpegInput() override { Release(); }
  int sample_rate() const override { return rate_; }
  int channels() const override { return channels_; }
  const std::string& name() const override { return name_; }

  std::size_t Read(float* out, std::size_t max_frames) override {
    while (ready_.size() < static_cast<std::size_t>(channels_) && Decode()) {
    }
    const std::size_t frames = std::min(max_frames, ready_.size() / static_cast<std::size_t>(channels_));
    std::copy_n(ready_.begin(), frames * static_cast<std::size_t>(channels_), out);
    ready_.erase(ready_.begin(), ready_.begin() + static_cast<std::ptrdiff_t>(frames * channels_));
    if (realtime_ && frames > 0) Pace(frames);
    return frames;
  }

 private:
  void Open(const std::string& device, const std::string& url) {
    const std::string& spec = name_;
    // Our one-line errors say what FFmpeg's warnings would; a level someone chose is kept.
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
    const AVInputFormat* format = nullptr;
    if (!device.empty()) {
      AvDevice(spec);
      format = av_find_input_format(device.c_str());
      if (!format) throw Error(spec + ": FFmpeg has no input device '" + device + "' (libavdevice)");
    }
    // "file:" pins the file protocol: a name with a colon is never a URL (no network opened).
    const std::string target = device.empty() ? "file:" + url : url;
    if (const int rc = avformat_open_input(&format_, target.c_str(), format, nullptr); rc < 0)
      throw Error(spec + ": cannot open " + (device.empty() ? "the file" : "the device") + " (" + AvError(rc) + ")");
    if (const int rc = avformat_find_stream_info(format_, nullptr); rc < 0)
      throw Error(spec + ": cannot read stream info (" + AvError(rc) + ")");
    const AVCodec* codec = nullptr;
    stream_ = av_find_best_stream(format_, AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
    if (stream_ < 0 || !codec) throw Error(spec + ": has no audio stream FFmpeg decodes");
    decoder_ = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(decoder_, format_->streams[stream_]->codecpar);
    if (const int rc = avcodec_open2(decoder_, codec, nullptr); rc < 0)
      throw Error(spec + ": cannot open its audio decoder (" + AvError(rc) + ")");
    rate_ = decoder_->sample_rate;
    channels_ = decoder_->ch_layout.nb_channels;
    if (rate_ < 1 || channels_ < 1) throw Error(spec + ": its audio has no sample rate or channel count");
    if (const int rc = swr_alloc_set_opts2(&resampler_, &decoder_->ch_layout, AV_SAMPLE_FMT_FLT, rate_,
                                           &decoder_->ch_layout, decoder_->sample_fmt, rate_, 0, nullptr);
        rc < 0 || swr_init(resampler_) < 0)
      throw Error(spec + ": cannot convert its samples to float");
    packet_ = av_packet_alloc();
    frame_ = av_frame_alloc();
    if (!packet_ || !frame_) throw Error(spec + ": out of memory");
  }

  void Release() {
    av_frame_free(&frame_);
    av_packet_free(&packet_);
    swr_free(&resampler_);
    avcodec_free_context(&decoder_);
    avformat_close_input(&format_);
  }

  // No faster than real time: each piece leaves when the clock reaches its end.
  void Pace(std::size_t frames) {
    using Clock = std::chrono::steady_clock;
    if (delivered_ == 0) start_ = Clock::now();
    delivered_ += frames;
    const auto due = start_ + std::chrono::duration<double>(static_cast<double>(delivered_) / rate_);
    std::this_thread::sleep_until(std::chrono::time_point_cast<Clock::duration>(due));
  }

  // Decodes more samples into ready_; false at the end of the input.
  bool Decode() {
    for (;;) {
      const int got = avcodec_receive_frame(decoder_, frame_);
      if (got == 0) {
        Convert();
        return true;
      }
      if (got == AVERROR_EOF) return false;
      if (got != AVERROR(EAGAIN)) throw Error(name_ + ": cannot decode its audio (" + AvError(got) + ")");
      if (flushed_) return false;
      const int rc = av_read_frame(format_, packet_);
      if (rc == AVERROR_EOF) {
        avcodec_send_packet(decoder_, nullptr);  // drain the decoder
        flushed_ = true;
        continue;
      }
      if (rc < 0) throw Error(name_ + ": cannot read it (" + AvError(rc) + ")");
      if (packet_->stream_index == stream_) {
        const int sent = avcodec_send_packet(decoder_, packet_);
        if (sent < 0 && sent != AVERROR(EAGAIN) && sent != AVERROR_INVALIDDATA)
          throw Error(name_ + ": cannot decode its audio (" + AvError(sent) + ")");
      }
      av_packet_unref(packet_);
    }
  }

  void Convert() {
    const std::size_t at = ready_.size();
    ready_.resize(at + static_cast<std::size_t>(frame_->nb_samples) * static_cast<std::size_t>(channels_));
    auto* dst = reinterpret_cast<std::uint8_t*>(ready_.data() + at);
    const int n = swr_convert(resampler_, &dst, frame_->nb_samples, const_cast<const std::uint8_t**>(frame_->extended_data),
                              frame_->nb_samples);
    if (n < 0) throw Error(name_ + ": cannot convert its samples (" + AvError(n) + ")");
    ready_.resize(at + static_cast<std::size_t>(n) * static_cast<std::size_t>(channels_));
    av_frame_unref(frame_);
  }

  std::string name_;
  bool realtime_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* decoder_ = nullptr;
  SwrContext* resampler_ = nullptr;
  AVPacket* packet_ = nullptr;
  AVFrame* frame_ = nullptr;
  int stream_ = -1, rate_ = 0, channels_ = 0;
  bool flushed_ = false;
  std::vector<float> ready_;
  std::size_t delivered_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// The name before the first ':' when it is one of libavdevice's input devices.
std::string DeviceOf(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos || colon == 0) return {};
  const std::string name = spec.substr(0, colon);
  const LibAvDevice& av = AvDevice(spec);
  for (const AVInputFormat* f = nullptr; (f = av.audio_device_next(f));)
    if (name == f->name) return name;
  for (const AVInputFormat* f = nullptr; (f = av.video_device_next(f));)
    if (name == f->name) return name;  // lavfi is listed among the video devices; it makes audio too
  return {};
}

}  // namespace

std::unique_ptr<AudioInput> AudioInput::Open(const std::string& spec, const AudioInputOptions& options,
                                             const PcmFormat& format) {
  if (spec.empty() || spec == "-") return std::make_unique<RawPcmInput>(format);
  const std::string device = DeviceOf(spec);
  const std::string url = device.empty() ? spec : spec.substr(device.size() + 1);
  return std::make_unique<FfmpegInput>(spec, device, url, options.realtime);
}

}  // namespace voxface::live
