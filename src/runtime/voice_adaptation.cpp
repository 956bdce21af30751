#include "runtime/voice_adaptation.h"

#include "core/error.h"
#include "features/voice_pitch.h"
#include "runtime/warp.h"

namespace vox::runtime {

VoiceAdaptation AdaptToVoice(const model::VoxfaceModel& model,
                             const std::vector<std::unique_ptr<audio::AudioSource>>& audio) {
  VoiceAdaptation a;
  a.reference_f0_hz = model.feature_config.value("reference_f0_hz", 0.0);
  if (!(a.reference_f0_hz > 0))
    Fail("adapt: the model records no training speaker's pitch (trained before voxface learnt it): "
         "retrain it with voxface train");
  if (audio.empty()) Fail("adapt: no audio given");
  std::vector<double> f0;
  for (const std::unique_ptr<audio::AudioSource>& source : audio) {
    if (source->sample_rate() != 16000)
      Fail("{}: audio at {} Hz, adaptation reads 16 kHz", source->name(), source->sample_rate());
    a.audio.push_back(source->name());
    // Counted through a tap on the samples, so the duration is the audio's, not the frames'.
    struct Counting : audio::AudioSource {
      audio::AudioSource& inner;
      std::int64_t n = 0;
      explicit Counting(audio::AudioSource& s) : inner(s) {}
      int sample_rate() const override { return inner.sample_rate(); }
      int source_rate() const override { return inner.source_rate(); }
      int source_channels() const override { return inner.source_channels(); }
      const std::string& name() const override { return inner.name(); }
      std::size_t Read(float* out, std::size_t max) override {
        const std::size_t got = inner.Read(out, max);
        n += static_cast<std::int64_t>(got);
        return got;
      }
    } counting(*source);
    const std::vector<double> v = WithContext(source->name(), [&] { return features::VoicedF0(counting); });
    f0.insert(f0.end(), v.begin(), v.end());
    a.seconds += static_cast<double>(counting.n) / 16000.0;
  }
  a.voiced_seconds = static_cast<double>(f0.size()) * 0.010;  // 10 ms analysis frames
  if (a.voiced_seconds < kMinVoicedSeconds)
    Fail("adapt: {:.1f} s of voiced speech in {:.1f} s of audio; adaptation needs at least {:.0f} s voiced "
         "(a few sentences of the voice)",
         a.voiced_seconds, a.seconds, kMinVoicedSeconds);
  a.median_f0_hz = features::MedianF0(std::move(f0));
  a.warp = PitchWarp(a.median_f0_hz, a.reference_f0_hz);
  return a;
}

model::VoxfaceModel Adapted(const model::VoxfaceModel& model, const VoiceAdaptation& a) {
  model::VoxfaceModel m = model;
  m.feature_config["warp"] = a.warp;
  m.provenance["adaptation"] = {{"method", "vtln-pitch"},
                                {"audio", a.audio},
                                {"seconds", a.seconds},
                                {"voiced_seconds", a.voiced_seconds},
                                {"median_f0_hz", a.median_f0_hz},
                                {"reference_f0_hz", a.reference_f0_hz},
                                {"warp", a.warp}};
  m.Validate();
  return m;
}

double StoredWarp(const model::VoxfaceModel& model) {
  const double w = model.feature_config.value("warp", 1.0);
  if (!(w >= 0.8 && w <= 1.25)) Fail("model: its stored warp {} is outside [0.8, 1.25]", w);
  return w;
}

}  // namespace vox::runtime
