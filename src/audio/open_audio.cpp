// OpenAudio: validates the path, picks a decoder (libsndfile first for audio files, FFmpeg for
// containers and as the fallback, raw PCM for "-") and wraps it in the shared downmix/resample
// pipeline; OpenNativeAudio hands out the same decoder without that pipeline.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <system_error>
#include <vector>

#include "audio/audio_source.h"
#include "audio/decode_pipeline.h"
#include "audio/downmix.h"
#include "audio/ffmpeg_source.h"
#include "audio/raw_pcm_source.h"
#include "audio/sndfile_source.h"
#include "core/error.h"
#include "core/file_format.h"

namespace vox::audio {
namespace {

// Containers that hold video (or audio codecs libsndfile lacks) go straight to FFmpeg:
// libsndfile cannot demux them, and its MP3 sniffer must not get a chance to lock onto an
// MPEG frame sync inside a program stream.
constexpr std::array<std::string_view, 16> kContainerExtensions = {
    ".mpg", ".mpeg", ".mp4", ".m4a", ".m4v", ".mov", ".mkv", ".webm",
    ".avi", ".ts",   ".mts", ".flv", ".3gp", ".wmv", ".wma", ".aac"};

bool IsContainer(const std::filesystem::path& path) {
  const std::string ext = LowerExtension(path);
  return std::find(kContainerExtensions.begin(), kContainerExtensions.end(), ext) !=
         kContainerExtensions.end();
}

// Checks the cheap things first so the user sees "no such file" rather than a decoder's guess.
void CheckReadableFile(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) Fail("{}: no such file", path);
  if (std::filesystem::is_directory(status)) Fail("{}: is a directory, not an audio file", path);
  if (std::filesystem::is_regular_file(status) && std::filesystem::file_size(path, ec) == 0 &&
      !ec)
    Fail("{}: file is empty", path);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) Fail("{}: cannot open for reading", path);
  std::fclose(f);
}

// True when `head` (a file's first bytes) is all printable text: no audio or video format.
bool IsText(std::string_view head) {
  return !head.empty() && std::all_of(head.begin(), head.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return c == '\n' || c == '\r' || c == '\t' || (c >= 0x20 && c < 0x7f);
  });
}

// A file whose first bytes are all printable text is no audio or video format; said at once,
// before a decoder's sniffer (libsndfile's MP3 reader prints "Illegal Audio-MPEG-Header" notes
// to stderr while it searches) gets to guess.
void RefuseText(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return;
  std::array<char, 512> head;
  const std::size_t n = std::fread(head.data(), 1, head.size(), f);
  std::fclose(f);
  if (IsText(std::string_view(head.data(), n))) Fail("{}: a text file, not audio or video", path);
}

// libsndfile first, FFmpeg second; `sndfile` and `ffmpeg` open the same input, `path` names it.
template <typename Sndfile, typename Ffmpeg>
std::unique_ptr<FrameDecoder> FirstDecoder(const std::string& path, Sndfile&& sndfile, Ffmpeg&& ffmpeg) {
  std::string sndfile_why;
  if (auto decoder = sndfile(sndfile_why)) return decoder;
  // libsndfile does not know the format: let FFmpeg try (AC-3, WavPack, odd WAV codecs, ...).
  // If it fails too, report both verdicts in one line.
  try {
    return ffmpeg();
  } catch (const Error& ffmpeg_error) {
    std::string ffmpeg_why = ffmpeg_error.what();
    if (ffmpeg_why.rfind(path + ": ", 0) == 0) ffmpeg_why.erase(0, path.size() + 2);
    Fail("{}: not a supported audio file (libsndfile: {}; FFmpeg: {})", path, sndfile_why,
         ffmpeg_why);
  }
}

std::unique_ptr<FrameDecoder> OpenFileDecoder(const std::string& path) {
  RefuseText(path);
  if (IsContainer(path)) return OpenFfmpegDecoder(path);
  return FirstDecoder(
      path, [&](std::string& why) { return OpenSndfileDecoder(path, why); },
      [&] { return OpenFfmpegDecoder(path); });
}

// A decoder's frames averaged to one channel, at its rate.
class MonoMix final : public FrameDecoder {
 public:
  explicit MonoMix(std::unique_ptr<FrameDecoder> decoder) : decoder_(std::move(decoder)) {}
  int rate() const override { return decoder_->rate(); }
  int channels() const override { return 1; }
  std::size_t ReadFrames(float* out, std::size_t max_frames) override {
    buffer_.resize(max_frames * static_cast<std::size_t>(decoder_->channels()));
    const std::size_t n = decoder_->ReadFrames(buffer_.data(), max_frames);
    DownmixToMono(buffer_.data(), n, decoder_->channels(), out);
    return n;
  }

 private:
  std::unique_ptr<FrameDecoder> decoder_;
  std::vector<float> buffer_;
};

}  // namespace

void OpenAudioOptions::Validate() const {
  // 4 kHz is the lowest rate that still carries the first two formants (TR-98-20 §3 features);
  // 384 kHz is the highest any converter produces. Outside that range it is a typo.
  if (target_rate < 4000 || target_rate > 384000)
    FailOption("audio: target_rate {} Hz is outside 4000..384000", target_rate);
  if (raw_rate < 0 || raw_rate > 384000)
    FailOption("audio: raw_rate {} Hz is outside 1..384000 (0 = not given)", raw_rate);
  if (raw_channels < 1 || raw_channels > kMaxChannels)
    FailOption("audio: raw_channels {} is outside 1..{}", raw_channels, kMaxChannels);
  if (!(max_seconds > 0)) FailOption("audio: max_seconds {} is not positive", max_seconds);
}

std::unique_ptr<AudioSource> OpenRawPcm(std::FILE* stream, const std::string& name,
                                        const OpenAudioOptions& options) {
  options.Validate();
  return MakeDecodedSource(OpenRawPcmDecoder(stream, name, options.raw_rate, options.raw_channels),
                           name, options);
}

std::unique_ptr<AudioSource> OpenAudio(const std::string& path, const OpenAudioOptions& options) {
  options.Validate();
  if (path == "-") return OpenRawPcm(stdin, "<stdin>", options);
  CheckReadableFile(path);
  return MakeDecodedSource(OpenFileDecoder(path), path, options);
}

std::unique_ptr<AudioSource> OpenAudioBytes(std::shared_ptr<const std::string> bytes,
                                            const std::string& name, const OpenAudioOptions& options) {
  options.Validate();
  VOX_ASSERT(bytes != nullptr);
  if (bytes->empty()) Fail("{}: no bytes, not an audio file", name);
  if (IsText(std::string_view(*bytes).substr(0, 512))) Fail("{}: a text file, not audio or video", name);
  if (IsContainer(name)) return MakeDecodedSource(OpenFfmpegDecoder(bytes, name), name, options);
  return MakeDecodedSource(
      FirstDecoder(
          name, [&](std::string& why) { return OpenSndfileDecoder(bytes, name, why); },
          [&] { return OpenFfmpegDecoder(bytes, name); }),
      name, options);
}

std::unique_ptr<FrameDecoder> OpenNativeAudio(const std::string& path, int max_channels) {
  if (path == "-") Fail("<stdin>: standard input cannot be read again for its native audio");
  CheckReadableFile(path);
  auto decoder = OpenFileDecoder(path);
  if (decoder->rate() <= 0 || decoder->channels() <= 0)
    Fail("{}: invalid stream ({} Hz, {} channels)", path, decoder->rate(), decoder->channels());
  if (max_channels > 0 && decoder->channels() > max_channels)
    return std::make_unique<MonoMix>(std::move(decoder));
  return decoder;
}

std::vector<float> ReadAllSamples(AudioSource& source) {
  std::vector<float> samples;
  constexpr std::size_t kChunk = 16384;  // 1 s at 16 kHz per call; the vector grows geometrically
  std::size_t got = 0;
  do {
    samples.resize(samples.size() + kChunk);
    got = source.Read(samples.data() + samples.size() - kChunk, kChunk);
    samples.resize(samples.size() - kChunk + got);
  } while (got > 0);
  return samples;
}

}  // namespace vox::audio
