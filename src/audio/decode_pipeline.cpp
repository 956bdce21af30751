#include "audio/decode_pipeline.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "audio/downmix.h"
#include "audio/resampler.h"
#include "core/error.h"

namespace vox::audio {

long long FrameDecoder::frames() const { return -1; }
std::int64_t AudioSource::length() const { return -1; }
namespace {

class DecodedSource final : public AudioSource {
 public:
  DecodedSource(std::unique_ptr<FrameDecoder> decoder, std::string name, int target_rate, double max_seconds)
      : decoder_(std::move(decoder)),
        name_(std::move(name)),
        target_rate_(target_rate),
        max_frames_(static_cast<std::size_t>(max_seconds * decoder_->rate())),
        max_seconds_(max_seconds),
        resampler_(decoder_->rate(), target_rate),
        frames_(kDecodeBlockFrames * static_cast<std::size_t>(decoder_->channels())) {}

  int sample_rate() const override { return target_rate_; }
  int source_rate() const override { return decoder_->rate(); }
  int source_channels() const override { return decoder_->channels(); }
  const std::string& name() const override { return name_; }
  std::int64_t length() const override {
    const long long frames = decoder_->frames();
    if (frames < 0) return -1;
    return static_cast<std::int64_t>(std::llround(static_cast<double>(frames) * target_rate_ / decoder_->rate()));
  }

  std::size_t Read(float* out, std::size_t max_samples) override {
    std::size_t written = 0;
    while (written < max_samples) {
      if (pos_ < ready_.size()) {
        const std::size_t n = std::min(max_samples - written, ready_.size() - pos_);
        std::copy_n(ready_.begin() + static_cast<std::ptrdiff_t>(pos_), n, out + written);
        pos_ += n;
        written += n;
        continue;
      }
      if (finished_) break;
      Refill();
    }
    return written;
  }

 private:
  // Decodes one block into ready_ (possibly empty while soxr primes its filter).
  void Refill() {
    ready_.clear();
    pos_ = 0;
    const std::size_t n = decoder_->ReadFrames(frames_.data(), kDecodeBlockFrames);
    if (n == 0) {
      resampler_.Flush(ready_);
      finished_ = true;
    } else {
      VOX_ASSERT(n <= kDecodeBlockFrames);
      // In place: the mono write index never overtakes the interleaved read index.
      DownmixToMono(frames_.data(), n, decoder_->channels(), frames_.data());
      for (std::size_t i = 0; i < n; ++i) {
        // Float WAV/FLAC can carry NaN or Inf; one would poison every feature downstream.
        if (!std::isfinite(frames_[i]))
          Fail("{}: non-finite sample at {:.3f} s", name_,
               static_cast<double>(frames_decoded_ + i) / decoder_->rate());
        // Clamped before resampling too: soxr's filter overflows on finite floats near 3e38
        // (a float file's garbage) into Inf - Inf = NaN, which no clamp afterwards removes.
        frames_[i] = std::clamp(frames_[i], -1.0f, 1.0f);
      }
      frames_decoded_ += n;
      if (frames_decoded_ > max_frames_)
        Fail("{}: longer than the {:g} s limit (OpenAudioOptions::max_seconds; docs/limits.md)", name_, max_seconds_);
      resampler_.Process(frames_.data(), n, ready_);
    }
    // The interface promises [-1, 1]: float files may exceed full scale, and resampling a
    // clipped waveform overshoots it by a few percent (Gibbs). Clamp rather than rescale, so
    // unclipped audio keeps its level.
    for (float& x : ready_) x = std::clamp(x, -1.0f, 1.0f);
  }

  std::unique_ptr<FrameDecoder> decoder_;
  std::string name_;
  int target_rate_;
  std::size_t max_frames_;
  double max_seconds_;
  Resampler resampler_;
  std::vector<float> frames_;  // one block, interleaved, downmixed in place
  std::vector<float> ready_;   // resampled output not yet returned
  std::size_t pos_ = 0;
  std::size_t frames_decoded_ = 0;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<AudioSource> MakeDecodedSource(std::unique_ptr<FrameDecoder> decoder,
                                               std::string name,
                                               const OpenAudioOptions& options) {
  VOX_ASSERT(decoder != nullptr);
  if (decoder->rate() <= 0 || decoder->channels() <= 0)
    Fail("{}: invalid stream ({} Hz, {} channels)", name, decoder->rate(), decoder->channels());
  if (decoder->rate() < kMinSourceRate || decoder->rate() > kMaxSourceRate)
    Fail("{}: a sample rate of {} Hz is outside {}..{} Hz (docs/limits.md)", name, decoder->rate(), kMinSourceRate,
         kMaxSourceRate);
  if (decoder->channels() > kMaxChannels)
    Fail("{}: {} channels is more than the {} accepted (docs/limits.md)", name, decoder->channels(), kMaxChannels);
  if (decoder->frames() > 0 && static_cast<double>(decoder->frames()) > options.max_seconds * decoder->rate())
    Fail("{}: {:.0f} s is longer than the {:g} s limit (OpenAudioOptions::max_seconds; docs/limits.md)", name,
         static_cast<double>(decoder->frames()) / decoder->rate(), options.max_seconds);
  const std::string context = name;  // `name` moves into the source below
  return WithContext(context, [&] {
    return std::unique_ptr<AudioSource>(
        new DecodedSource(std::move(decoder), std::move(name), options.target_rate, options.max_seconds));
  });
}

}  // namespace vox::audio
