#include "runtime/voice_adaptation.h"

#include "core/error.h"
#include "features/voice_pitch.h"
#include "audio/memory_source.h"
#include "phonetic/phone_posteriors.h"
#include "runtime/animate.h"
#include "runtime/warp.h"

namespace vox::runtime {

namespace {

// The fMLLR transform (fmllr.h) of the model's features of the voice, under its warp: the
// features of every source (each normalised on its own, as animate does) as one sequence.
void EstimateTransform(const model::VoxfaceModel& model, const std::vector<std::vector<float>>& samples,
                       VoiceAdaptation* a) {
  // From the model as trained: a warp or a transform stored by an earlier adaptation is not
  // applied on top.
  model::VoxfaceModel base = model;
  base.feature_config.erase("warp");
  base.feature_config.erase("fmllr");
  AnimateOptions options;
  options.warp = a->warp;
  const Animator animator(base, options);
  const Eigen::Index cap = std::llround(kMaxTransformSeconds * base.fps());
  Eigen::MatrixXd all;
  for (std::size_t i = 0; i < samples.size() && all.rows() < cap; ++i) {
    auto source = audio::OpenSamples(samples[i].data(), samples[i].size(), 16000, 1, a->audio[i], animator.open_options());
    const Eigen::MatrixXd x = animator.Features(*source);
    const Eigen::Index take = std::min(x.rows(), cap - all.rows());
    all.conservativeResize(all.rows() + take, x.cols());
    all.bottomRows(take) = x.topRows(take);
  }
  const model::VoxfaceModel used = ModelFor(base, options);
  const FmllrOptions o;
  if (all.rows() < o.min_frames)
    Fail("adapt: {:.1f} s of audio; the feature transform needs at least {:.1f} s", a->seconds, o.min_frames / base.fps());
  const auto acoustic = static_cast<int>(phonetic::AcousticColumns(used.feature_columns));
  const FmllrResult r = EstimateFmllr(used.vocal, all, TransformBlocks(used.feature_columns, acoustic), o);
  a->transform = r.transform;
  a->transform_frames = static_cast<int>(all.rows());
  a->log_likelihood_before = r.log_likelihood.front();
  a->log_likelihood_after = r.log_likelihood.back();
}

}  // namespace

VoiceAdaptation AdaptToVoice(const model::VoxfaceModel& model,
                             const std::vector<std::unique_ptr<audio::AudioSource>>& audio) {
  VoiceAdaptation a;
  a.reference_f0_hz = model.feature_config.value("reference_f0_hz", 0.0);
  if (!(a.reference_f0_hz > 0))
    Fail("adapt: the model records no training speaker's pitch (trained before voxface learnt it): "
         "retrain it with voxface train");
  if (audio.empty()) Fail("adapt: no audio given");
  std::vector<double> f0;
  std::vector<std::vector<float>> samples;  // per source
  for (const std::unique_ptr<audio::AudioSource>& source : audio) {
    if (source->sample_rate() != 16000)
      Fail("{}: audio at {} Hz, adaptation reads 16 kHz", source->name(), source->sample_rate());
    a.audio.push_back(source->name());
    // Held through a tap on the samples (the duration is the audio's, not the frames'), for the
    // features the transform is estimated on once the warp is known.
    struct Counting : audio::AudioSource {
      audio::AudioSource& inner;
      std::int64_t n = 0;
      std::vector<float> held;
      explicit Counting(audio::AudioSource& s) : inner(s) {}
      int sample_rate() const override { return inner.sample_rate(); }
      int source_rate() const override { return inner.source_rate(); }
      int source_channels() const override { return inner.source_channels(); }
      const std::string& name() const override { return inner.name(); }
      std::size_t Read(float* out, std::size_t max) override {
        const std::size_t got = inner.Read(out, max);
        n += static_cast<std::int64_t>(got);
        held.insert(held.end(), out, out + got);
        return got;
      }
    } counting(*source);
    const std::vector<double> v = WithContext(source->name(), [&] { return features::VoicedF0(counting); });
    f0.insert(f0.end(), v.begin(), v.end());
    a.seconds += static_cast<double>(counting.n) / 16000.0;
    samples.push_back(std::move(counting.held));
  }
  a.voiced_seconds = static_cast<double>(f0.size()) * 0.010;  // 10 ms analysis frames
  if (a.voiced_seconds < kMinVoicedSeconds)
    Fail("adapt: {:.1f} s of voiced speech in {:.1f} s of audio; adaptation needs at least {:.0f} s voiced "
         "(a few sentences of the voice)",
         a.voiced_seconds, a.seconds, kMinVoicedSeconds);
  a.median_f0_hz = features::MedianF0(std::move(f0));
  a.warp = PitchWarp(a.median_f0_hz, a.reference_f0_hz);
  EstimateTransform(model, samples, &a);
  return a;
}

model::VoxfaceModel Adapted(const model::VoxfaceModel& model, const VoiceAdaptation& a) {
  model::VoxfaceModel m = model;
  m.feature_config["warp"] = a.warp;
  if (!a.transform.empty()) m.feature_config["fmllr"] = ToJson(a.transform);
  else m.feature_config.erase("fmllr");
  m.provenance["adaptation"] = {{"method", a.transform.empty() ? "vtln-pitch" : "vtln-pitch+fmllr"},
                                {"audio", a.audio},
                                {"seconds", a.seconds},
                                {"voiced_seconds", a.voiced_seconds},
                                {"median_f0_hz", a.median_f0_hz},
                                {"reference_f0_hz", a.reference_f0_hz},
                                {"warp", a.warp},
                                {"fmllr_frames", a.transform_frames},
                                {"fmllr_log_likelihood", {a.log_likelihood_before, a.log_likelihood_after}}};
  m.Validate();
  return m;
}

double StoredWarp(const model::VoxfaceModel& model) {
  const double w = model.feature_config.value("warp", 1.0);
  if (!(w >= 0.8 && w <= 1.25)) Fail("model: its stored warp {} is outside [0.8, 1.25]", w);
  return w;
}

}  // namespace vox::runtime
