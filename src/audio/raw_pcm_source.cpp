#include "audio/raw_pcm_source.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/error.h"

namespace vox::audio {
namespace {

constexpr int kBytesPerSample = 2;  // signed 16-bit
// 1/32768, as libsndfile normalises 16-bit PCM, so "-" and a WAV of the same samples agree.
constexpr float kScale = 1.0f / 32768.0f;

class RawPcmDecoder final : public FrameDecoder {
 public:
  RawPcmDecoder(std::FILE* stream, std::string name, int rate, int channels)
      : stream_(stream), name_(std::move(name)), rate_(rate), channels_(channels) {}

  int rate() const override { return rate_; }
  int channels() const override { return channels_; }

  std::size_t ReadFrames(float* interleaved, std::size_t max_frames) override {
    const std::size_t frame_bytes = static_cast<std::size_t>(channels_) * kBytesPerSample;
    bytes_.resize(max_frames * frame_bytes);
    // Pipes return short reads: keep reading until the block is full or the stream ends, so a
    // frame is only ever split at the very end (and then dropped).
    std::size_t have = 0;
    while (have < bytes_.size() && !eof_) {
      const std::size_t got = std::fread(bytes_.data() + have, 1, bytes_.size() - have, stream_);
      have += got;
      if (got == 0) {
        if (std::ferror(stream_))
          Fail("{}: read failed: {}", name_, std::strerror(errno));
        eof_ = true;
      }
    }
    const std::size_t frames = have / frame_bytes;
    const std::size_t samples = frames * static_cast<std::size_t>(channels_);
    for (std::size_t i = 0; i < samples; ++i) {
      const auto lo = static_cast<std::uint16_t>(bytes_[2 * i]);
      const auto hi = static_cast<std::uint16_t>(bytes_[2 * i + 1]);
      // Assemble little-endian explicitly so the result does not depend on the host's order.
      const auto value = static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
      interleaved[i] = static_cast<float>(value) * kScale;
    }
    return frames;
  }

 private:
  std::FILE* stream_;
  std::string name_;
  int rate_;
  int channels_;
  std::vector<unsigned char> bytes_;
  bool eof_ = false;
};

}  // namespace

std::unique_ptr<FrameDecoder> OpenRawPcmDecoder(std::FILE* stream, const std::string& name,
                                                int rate, int channels) {
  VOX_ASSERT(stream != nullptr);
  if (rate <= 0)
    Fail("{}: raw PCM needs its sample rate (raw_rate, e.g. --raw-rate 16000)", name);
  if (channels <= 0) Fail("{}: raw PCM channel count must be positive (got {})", name, channels);
  return std::make_unique<RawPcmDecoder>(stream, name, rate, channels);
}

}  // namespace vox::audio
