#include "runtime/animate.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "audio/memory_source.h"
#include "core/log.h"
#include "features/periodicity.h"
#include "features/phonetic_stream.h"
#include "features/video_alignment.h"
#include "features/voice_pitch.h"
#include "phonetic/phone_posteriors.h"
#include "runtime/fmllr.h"
#include "runtime/motion_decoder.h"
#include "runtime/voice_adaptation.h"
#include "runtime/warp.h"

#include "features/frame_sink.h"
#include "features/running_normalizer.h"
#include "core/error.h"
#include "synth/pos_vel_states.h"
#include "features/feature_config_json.h"

namespace vox::runtime {

AnimateScratch::AnimateScratch() = default;
AnimateScratch::AnimateScratch(AnimateScratch&&) noexcept = default;
AnimateScratch& AnimateScratch::operator=(AnimateScratch&&) noexcept = default;
AnimateScratch::~AnimateScratch() = default;

Animation::Animation() = default;
Animation::Animation(const Animation&) = default;
Animation::Animation(Animation&&) noexcept = default;
Animation& Animation::operator=(const Animation&) = default;
Animation& Animation::operator=(Animation&&) noexcept = default;
Animation::~Animation() = default;

namespace {

// The model as this animator uses it: validated, and without its phonetic stream when the
// options leave it out. A Gaussian's marginal over some of its dimensions is the Gaussian of their
// mean and covariance block, so each state's density over the acoustic features alone is exact.
hmm::GaussianHmm Marginal(hmm::GaussianHmm h, Eigen::Index d) {
  for (hmm::Gaussian& g : h.outputs) {
    g.mean = Eigen::VectorXd(g.mean.head(d));
    g.covariance = Eigen::MatrixXd(g.covariance.topLeftCorner(d, d));
  }
  return h;
}

Eigen::Index AcousticDims(const model::VoxfaceModel& m) {
  return static_cast<Eigen::Index>(phonetic::AcousticColumns(m.feature_columns));
}

bool HasPhonetic(const model::VoxfaceModel& m) { return AcousticDims(m) < m.vocal.Dims(); }

// The fMLLR transform `voxface adapt` stored in the model (voice_adaptation.h), if any.
std::optional<FeatureTransform> StoredTransform(const model::VoxfaceModel& m, int acoustic_dims) {
  if (!m.feature_config.contains("fmllr")) return std::nullopt;
  return TransformFromJson(m.feature_config["fmllr"], acoustic_dims);  // checked by the model's Validate
}

// The raw energy column's value for 0.2 s of digital zeros through the model's pipeline (the
// dither floor of powspec.m), -inf without an energy column.
double SilenceEnergy(features::FeaturePipelineOptions o, int rate) {
  o.normalize = false;
  o.phonetic = false;
  o.num_video_frames = 0;
  const std::vector<float> zeros(static_cast<std::size_t>(rate / 5), 0.0f);
  auto source = audio::OpenSamples(zeros.data(), zeros.size(), rate, 1, "digital silence", {});
  features::FeatureTable table;
  features::ExtractFeatures(*source, o, &table);
  const auto col = std::find(table.columns.begin(), table.columns.end(), "energy");
  if (col == table.columns.end() || table.values.rows() == 0) return -std::numeric_limits<double>::infinity();
  return table.values.col(col - table.columns.begin()).maxCoeff();
}

}  // namespace

model::VoxfaceModel ModelFor(const model::VoxfaceModel& m, const AnimateOptions& options) {
  m.Validate();
  if (!HasPhonetic(m) || (options.phonetic && options.phonetic_weight > 0)) return m;
  model::VoxfaceModel out = m;
  out.feature_columns.resize(static_cast<std::size_t>(AcousticDims(m)));
  out.vocal = Marginal(m.vocal, AcousticDims(m));
  out.feature_config.erase("phonetic");
  return out;
}

namespace {

// Between the acoustic marginal (weight 0) and the joint density (1): the densities of the
// acoustic features alone, which the weighted emissions interpolate against.
std::optional<hmm::EmissionModel> AcousticEmissions(const model::VoxfaceModel& m, const AnimateOptions& o) {
  if (!HasPhonetic(m) || o.phonetic_weight >= 1.0) return std::nullopt;
  return hmm::EmissionModel(Marginal(m.vocal, AcousticDims(m)));
}

features::FeaturePipelineOptions ModelFeatures(const model::VoxfaceModel& m) {
  features::FeaturePipelineOptions o = features::FeatureConfigFromJson(m.feature_config);
  o.analysis_rate = false;
  o.fps = m.frame_rate;
  o.num_video_frames = 0;  // ceil(duration * fps): every frame centred inside the audio
  o.Validate();
  return o;
}

}  // namespace

void AnimateOptions::Validate() const {
  trajectory.Validate();
  if (!(gain > 0.0 && gain <= 10.0)) FailOption("animate: gain {} is outside (0, 10]", gain);
  if (!(warp >= 0.8 && warp <= 1.25)) FailOption("animate: warp {} is outside [0.8, 1.25]", warp);
  if (!(phonetic_weight >= 0.0 && phonetic_weight <= 1.0))
    FailOption("animate: phonetic weight {} is outside [0, 1]", phonetic_weight);
}

Animator::Animator(const Animator&) = default;
Animator::Animator(Animator&&) noexcept = default;
Animator& Animator::operator=(const Animator&) = default;
Animator& Animator::operator=(Animator&&) noexcept = default;
Animator::~Animator() = default;

Animator::Animator(const model::VoxfaceModel& model, const AnimateOptions& options)
    : model_((options.Validate(), ModelFor(model, options))),
      options_(options),
      features_(ModelFeatures(model_)),
      emissions_(model_.vocal),
      acoustic_emissions_(AcousticEmissions(model_, options_)),
      acoustic_dims_(AcousticDims(model_)),
      synthesizer_(synth::PosVelStates(model_.facial), options_.trajectory),
      silence_energy_(SilenceEnergy(features_, open_options().target_rate)),
      stored_transform_(StoredTransform(model_, static_cast<int>(acoustic_dims_))) {
  if (!options_.transcript.empty() && !features_.phonetic)
    LogInfo("animate: the model has no phonetic stream (voxface train --phonetic){}: the transcript is not used",
            options_.phonetic ? "" : " or --no-phonetic leaves it out");
}

int64_t Animator::OneFrame(int rate) const {
  // One frame lasts den/num s; anything shorter cannot carry even the first frame's interval.
  return (static_cast<int64_t>(rate) * model_.frame_rate.den + model_.frame_rate.num - 1) / model_.frame_rate.num;
}

struct Animator::Extracted {
  features::FeatureTable table;
  Eigen::VectorXd energy;  // raw log energy per frame (normalised features only)
  Eigen::VectorXd periodicity;  // per frame (Animation::periodicity)
  int64_t samples = 0;     // input samples read
};

Animator::Extracted Animator::Extract(audio::AudioSource& whole, double warp_factor,
                                      const ProgressReporter& progress) const {
  const int rate = whole.sample_rate();
  const Warp warp = warp_factor == 1.0 ? Warp{rate, rate} : Warp::Of(warp_factor, rate);
  // The phonetic stream decodes the whole utterance at once (a lattice over all of it), from the
  // voice as recorded (its acoustic model already spans many voices): held in memory, then read.
  std::vector<float> held;
  std::unique_ptr<audio::AudioSource> memory;
  audio::AudioSource* base = &whole;
  if (features_.phonetic) {
    held = audio::ReadAllSamples(whole);
    memory = audio::OpenSamples(held.data(), held.size(), rate, 1, whole.name(), open_options());
    base = memory.get();
  }
  audio::AudioSource& source = *base;
  std::unique_ptr<WarpedSource> warped;
  audio::AudioSource* input = &source;
  features::FeaturePipelineOptions fo = features_;
  if (!warp.none()) {
    warped = std::make_unique<WarpedSource>(source, warp);
    input = warped.get();
    fo.fps = warp.Fps(features_.fps);  // the warped signal is shorter or longer by alpha
  }
  Extracted out;
  std::unique_ptr<features::FrameSink> normalizing;
  std::unique_ptr<features::ColumnTap> raw_energy;
  features::FrameSink* sink = &out.table;
  if (features_.normalize) {
    // The controls tell silence from speech by the log energy in its own units: taken before
    // the per-utterance normalisation the model's features go through. The running form
    // normalises each row as it passes; the utterance's normalises the table in place once it is
    // complete (NormalizingSink's values without its copy of the table).
    features::FrameSink* next = &out.table;
    if (options_.running_normalization) {
      features::RunningNormalizationOptions r;
      r.normalization = features_.normalization;
      r.memory_frames = std::max(1, static_cast<int>(std::lround(kRunningMemorySeconds * model_.fps())));
      normalizing = std::make_unique<features::RunningNormalizingSink>(r, &out.table);
      next = normalizing.get();
    }
    raw_energy = std::make_unique<features::ColumnTap>("energy", next);
    sink = raw_energy.get();
  }
  features::FeaturePipeline pipeline(fo, rate, source.name());
  // On the signal the features hear (warped or not: a warp moves the pitch, not its presence);
  // only for a model with an energy column, the one voicing the periodicity gates.
  std::optional<features::FramePeriodicity> periodicity;
  const std::vector<std::string>& columns = model_.feature_columns;
  if (std::find(columns.begin(), columns.end(), "energy") != columns.end()) periodicity.emplace(rate, fo.fps);
  std::vector<float> block(1 << 14);
  int64_t pushed = 0;
  // In the motion's frames, as every stage reports: the input's samples read so far (the warp
  // reads them at its own pace) against its length, when the source knows it.
  const int64_t length = source.length();
  const int64_t total = length > 0 ? features::NumVideoFrames(length, rate, model_.frame_rate) : 0;
  out.table.Reserve(warped ? 0 : total);  // the pipeline's exact row count (a warp's may be one off)
  const auto frames_read = [&] {
    const int64_t read = warped ? warped->input_samples() : pushed;
    return read * model_.frame_rate.num / (static_cast<int64_t>(rate) * model_.frame_rate.den);
  };
  progress.Report(kAnalyseStage, "frames", 0, total);
  while (const std::size_t n = input->Read(block.data(), block.size())) {
    pipeline.Push(block.data(), n, sink);
    if (periodicity) periodicity->Push(block.data(), n);
    pushed += static_cast<int64_t>(n);
    progress.Report(kAnalyseStage, "frames", frames_read(), total);
  }
  out.samples = warped ? warped->input_samples() : pushed;
  if (out.samples < OneFrame(rate))
    Fail("{}: audio is {:.3f} s long, shorter than one frame ({:.3f} s at {} fps)", source.name(),
         static_cast<double>(out.samples) / rate,
         static_cast<double>(model_.frame_rate.den) / model_.frame_rate.num, model_.fps());
  pipeline.Finish(sink);
  if (features_.normalize && !options_.running_normalization)
    features::NormalizeColumns(features_.normalization, &out.table.values);
  progress.Report(kAnalyseStage, "frames", out.table.values.rows(), out.table.values.rows());
  features::AppendPhonetic(held, rate, features_, source.name(), &out.table, options_.transcript, progress);
  if (out.table.columns != model_.feature_columns)
    Fail("{}: the feature pipeline gives {} columns, the model was trained on {} other ones",
         source.name(), out.table.columns.size(), model_.feature_columns.size());
  out.energy = raw_energy ? raw_energy->values() : Eigen::VectorXd();
  if (periodicity) out.periodicity = periodicity->Finish(out.table.values.rows());
  if (warped) {
    // The resampler's rounding can leave the warped signal's frame count one off the input's.
    const Eigen::Index want = features::NumVideoFrames(out.samples, rate, model_.frame_rate);
    if (out.table.values.rows() != want && out.table.values.rows() > 0) {
      out.table.values = features::FitRows(out.table.values, want);
      if (out.energy.size()) out.energy = features::FitRows(out.energy, want).col(0);
      if (out.periodicity.size()) out.periodicity = features::FitRows(out.periodicity, want).col(0);
    }
  }
  return out;
}

double Animator::ChooseWarp(const std::vector<float>& samples, const std::string& name, double* f0_hz) const {
  const double reference = model_.feature_config.value("reference_f0_hz", 0.0);
  if (!(reference > 0))
    Fail("{}: the model records no training speaker's pitch, which --adapt compares the voice with "
         "(a model trained before voxface learnt it: retrain it, or give --warp)",
         name);
  auto source = audio::OpenSamples(samples.data(), samples.size(), open_options().target_rate, 1, name, open_options());
  const double f0 = features::MedianF0(features::VoicedF0(*source));
  if (f0_hz) *f0_hz = f0;
  return f0 > 0 ? PitchWarp(f0, reference) : 1.0;
}

Animator::Extracted Animator::Analyse(audio::AudioSource& source, const ProgressReporter& progress) const {
  const int rate = source.sample_rate();
  if (rate != open_options().target_rate)
    Fail("{}: audio at {} Hz, the model's features are computed at {} Hz", source.name(), rate,
         open_options().target_rate);
  // --warp given: that; else the warp `voxface adapt` stored (1 without one); --adapt: chosen here.
  double warp = options_.warp != 1.0 ? options_.warp : StoredWarp(model_);
  std::unique_ptr<ReplaySource> replay;
  audio::AudioSource* input = &source;
  if (options_.adapt) {
    // The first minute chooses the warp, then is read again with the rest.
    std::vector<float> head(static_cast<std::size_t>(kAdaptSeconds * rate));
    std::size_t have = 0;
    while (have < head.size())
      if (const std::size_t n = source.Read(head.data() + have, head.size() - have)) have += n;
      else break;
    head.resize(have);
    double f0 = 0;
    // Under one frame there is nothing to listen to: Extract reports the input as too short.
    if (static_cast<int64_t>(have) >= OneFrame(rate)) warp = ChooseWarp(head, source.name(), &f0);
    if (f0 > 0)
      LogInfo("animate: {}: VTLN warp {:.2f} (median pitch {:.0f} Hz over {:.1f} s, the model's speaker {:.0f} Hz)",
              source.name(), warp, f0, static_cast<double>(have) / rate,
              model_.feature_config.value("reference_f0_hz", 0.0));
    else
      LogInfo("animate: {}: no voiced speech in the first {:.1f} s: no VTLN warp", source.name(),
              static_cast<double>(have) / rate);
    replay = std::make_unique<ReplaySource>(std::move(head), source);
    input = replay.get();
  }
  return Extract(*input, warp, progress);
}

Eigen::MatrixXd Animator::Features(audio::AudioSource& source) const {
  Eigen::MatrixXd values = Analyse(source).table.values;
  AdaptFeatures(&values, source.name());
  return values;
}

void Animator::AdaptFeatures(Eigen::MatrixXd* features, const std::string& name) const {
  if (!options_.adapt) {
    if (stored_transform_) ApplyTransform(*stored_transform_, features);
    return;
  }
  // On the input itself, its first kAdaptSeconds (as the warp): a second pass over features
  // already computed.
  const FmllrOptions o;
  const auto listen = std::min<Eigen::Index>(features->rows(), std::llround(kAdaptSeconds * model_.fps()));
  if (listen < o.min_frames) {
    LogInfo("animate: {}: {:.1f} s is too short for fMLLR (at least {:.1f} s): the warp only", name,
            static_cast<double>(listen) / model_.fps(), o.min_frames / model_.fps());
    return;
  }
  const FmllrResult r = EstimateFmllr(model_.vocal, features->topRows(listen),
                                      TransformBlocks(model_.feature_columns, static_cast<int>(acoustic_dims_)), o);
  LogInfo("animate: {}: fMLLR over {:.1f} s: {:.2f} -> {:.2f} nats a frame", name,
          static_cast<double>(listen) / model_.fps(), r.log_likelihood.front(), r.log_likelihood.back());
  ApplyTransform(r.transform, features);
}

namespace {

// Run's, RunFeatures' and Decode's sink: the blocks gathered into one Animation.
class Gather final : public AnimationSink {
 public:
  explicit Gather(Animation* out) : out_(out) {}
  void Begin(const Animation& head, std::int64_t frames) override {
    *out_ = head;
    frames_ = static_cast<Eigen::Index>(frames);
    out_->states.resize(static_cast<std::size_t>(frames));
    out_->confidence.resize(frames_);
  }
  void Block(const MotionBlock& b) override {
    Animation& a = *out_;
    if (a.points.rows() == 0) {
      a.points.resize(frames_, b.points.cols());
      a.coefficients.resize(frames_, b.coefficients.cols());
    }
    const auto t0 = static_cast<Eigen::Index>(b.first);
    std::copy(b.states.begin(), b.states.end(), a.states.begin() + t0);
    a.confidence.segment(t0, b.size()) = b.confidence;
    a.points.middleRows(t0, b.size()) = b.points;
    a.coefficients.middleRows(t0, b.size()) = b.coefficients;
  }
  void End() override {}

 private:
  Animation* out_;
  Eigen::Index frames_ = 0;
};

}  // namespace

Animation Animator::Run(audio::AudioSource& source, const ProgressReporter& progress) const {
  Animation a;
  Gather gather(&a);
  RunBlocks(source, gather, progress);
  return a;
}

void Animator::RunBlocks(audio::AudioSource& source, AnimationSink& sink, const ProgressReporter& progress) const {
  Extracted x = Analyse(source, progress);
  AdaptFeatures(&x.table.values, source.name());
  Animation head = Head();
  head.energy = x.energy.size() ? std::move(x.energy) : EnergyColumn(x.table.values);
  head.periodicity = std::move(x.periodicity);
  head.silence_energy = silence_energy_;
  head.samples = x.samples;
  head.sample_rate = source.sample_rate();
  AnimateScratch scratch;
  DecodeBlocks(&x.table.values, source.name(), scratch, sink, head, progress);
}

Animation Animator::RunFeatures(const Eigen::MatrixXd& features, AnimateScratch& s) const {
  Animation head = Head();
  head.energy = EnergyColumn(features);
  head.silence_energy = silence_energy_;
  Animation a;
  Gather gather(&a);
  DecodeBlocks(&features, "features", s, gather, head, {});
  return a;
}

Animation Animator::Decode(AnimateScratch& s) const {
  Animation a;
  Gather gather(&a);
  DecodeBlocks(nullptr, "emissions", s, gather, Head(), {});
  return a;
}

Animation Animator::Head() const {
  Animation head;
  head.frame_rate = model_.frame_rate;
  head.point_names = model_.face_space.point_names();
  return head;
}

Eigen::VectorXd Animator::EnergyColumn(const Eigen::MatrixXd& features) const {
  // Normalised features have lost the level that tells silence from speech.
  const std::vector<std::string>& columns = model_.feature_columns;
  const auto col = std::find(columns.begin(), columns.end(), "energy");
  if (col == columns.end() || features_.normalize) return {};
  return features.col(col - columns.begin());
}

namespace {

void CheckFeatures(const Eigen::MatrixXd& features, Eigen::Index dims) {
  if (features.rows() == 0) Fail("no feature frames");
  if (features.cols() != dims) Fail("features have {} columns, the vocal HMM {}", features.cols(), dims);
  if (!features.allFinite()) Fail("features hold NaN or Inf");
}

// In blocks of frames, so the density scratch is block x D rather than T x D.
constexpr Eigen::Index kEmissionBlock = 1024;

}  // namespace

void Animator::EmissionsBlock(const Eigen::MatrixXd& features, Eigen::Index t0, Eigen::Index n,
                              AnimateScratch& s) const {
  s.block = features.middleRows(t0, n);
  emissions_.LogLikelihoods(s.block, s.block_log_b, s.emission);
  if (acoustic_emissions_) {
    // Multi-stream weighting (the stream exponents of HTK's multi-stream HMMs): the joint
    // log-density is the acoustic one plus the phonetic stream's given the acoustic; that
    // second term is scaled by the weight. log b = (1 - w) log b_acoustic + w log b_joint.
    s.block_acoustic = s.block.leftCols(acoustic_dims_);
    acoustic_emissions_->LogLikelihoods(s.block_acoustic, s.block_acoustic_log_b, s.emission);
    const double w = options_.phonetic_weight;
    s.block_log_b = w * s.block_log_b + (1.0 - w) * s.block_acoustic_log_b;
  }
}

void Animator::Emissions(const Eigen::MatrixXd& features, AnimateScratch& s) const {
  CheckFeatures(features, model_.vocal.Dims());
  const Eigen::Index t_total = features.rows();
  s.log_b.resize(t_total, model_.vocal.States());
  for (Eigen::Index t0 = 0; t0 < t_total; t0 += kEmissionBlock) {
    const Eigen::Index n = std::min(kEmissionBlock, t_total - t0);
    EmissionsBlock(features, t0, n, s);
    s.log_b.middleRows(t0, n) = s.block_log_b;
  }
}

void Animator::DecodeBlocks(const Eigen::MatrixXd* features, const std::string& name, AnimateScratch& s,
                            AnimationSink& sink, const Animation& head, const ProgressReporter& progress) const {
  const Eigen::Index frames = features ? features->rows() : s.log_b.rows();
  WithContext(name, [&] {
    if (features) CheckFeatures(*features, model_.vocal.Dims());
    else if (frames == 0 || s.log_b.cols() != model_.vocal.States())
      Fail("{} frames of {} emission log-likelihoods for {} states", frames, s.log_b.cols(), model_.vocal.States());
  });
  sink.Begin(head, frames);
  progress.Report(kSynthesiseStage, "frames", 0, frames);
  // TR-98-20 §2.3 (the Viterbi states, the posteriors, eq. 3), frame by frame over a window
  // that reaches kOfflineLag frames past each decided one.
  MotionDecoder decoder(*this, {kOfflineLag, kOfflineBlock}, name, [&](const MotionBlock& b) {
    sink.Block(b);
    progress.Report(kSynthesiseStage, "frames", b.first + b.size(), frames);
  });
  for (Eigen::Index t0 = 0; t0 < frames; t0 += kEmissionBlock) {
    const Eigen::Index n = std::min(kEmissionBlock, frames - t0);
    if (features) {
      WithContext(name, [&] { EmissionsBlock(*features, t0, n, s); });
      s.rows = s.block_log_b.transpose();
    } else {
      s.rows = s.log_b.middleRows(t0, n).transpose();
    }
    for (Eigen::Index k = 0; k < n; ++k) decoder.Push(s.rows.col(k).data());
  }
  decoder.Finish();
  sink.End();
}

}  // namespace vox::runtime
