#include "audio/memory_source.h"

#include <algorithm>

#include "audio/decode_pipeline.h"
#include "audio/frame_decoder.h"
#include "core/error.h"

namespace vox::audio {
namespace {

class MemoryDecoder final : public FrameDecoder {
 public:
  MemoryDecoder(const float* samples, std::size_t frames, int rate, int channels)
      : samples_(samples), frames_(frames), rate_(rate), channels_(channels) {}
  int rate() const override { return rate_; }
  int channels() const override { return channels_; }
  long long frames() const override { return static_cast<long long>(frames_); }
  std::size_t ReadFrames(float* interleaved, std::size_t max_frames) override {
    const std::size_t n = std::min(max_frames, frames_ - next_);
    const std::size_t c = static_cast<std::size_t>(channels_);
    std::copy(samples_ + next_ * c, samples_ + (next_ + n) * c, interleaved);
    next_ += n;
    return n;
  }

 private:
  const float* samples_;
  std::size_t frames_, next_ = 0;
  int rate_, channels_;
};

}  // namespace

std::unique_ptr<AudioSource> OpenSamples(const float* samples, std::size_t count, int rate, int channels,
                                         const std::string& name, const OpenAudioOptions& options) {
  // The limits are what any real recording sits well inside; past them the numbers are garbage
  // (an uninitialised field, a byte count passed as a rate), not audio.
  if (rate < 1 || rate > 10'000'000) Fail("{}: sample rate {} Hz is not a real audio rate", name, rate);
  if (channels < 1 || channels > 256) Fail("{}: {} channels is not a real channel count", name, channels);
  if (count % static_cast<std::size_t>(channels) != 0)
    Fail("{}: {} samples are not a whole number of {}-channel frames", name, count, channels);
  if (count > 0 && samples == nullptr) Fail("{}: no sample buffer", name);
  return MakeDecodedSource(
      std::make_unique<MemoryDecoder>(samples, count / static_cast<std::size_t>(channels), rate, channels),
      name, options);
}

}  // namespace vox::audio
