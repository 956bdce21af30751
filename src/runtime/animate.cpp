#include "runtime/animate.h"

#include <algorithm>
#include <memory>

#include "features/frame_sink.h"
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

const model::VoxfaceModel& Validated(const model::VoxfaceModel& m) {
  m.Validate();
  return m;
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
  if (!(gain > 0.0 && gain <= 10.0)) Fail("animate: gain {} is outside (0, 10]", gain);
}

Animator::Animator(const model::VoxfaceModel& model, const AnimateOptions& options)
    : model_(Validated(model)),
      options_((options.Validate(), options)),
      features_(ModelFeatures(model_)),
      emissions_(model_.vocal),
      synthesizer_(synth::PosVelStates(model_.facial), options_.trajectory) {}

Animation Animator::Run(audio::AudioSource& source) const {
  const int rate = source.sample_rate();
  if (rate != open_options().target_rate)
    Fail("{}: audio at {} Hz, the model's features are computed at {} Hz", source.name(), rate,
         open_options().target_rate);
  features::FeatureTable table;
  std::unique_ptr<features::NormalizingSink> normalizing;
  std::unique_ptr<features::ColumnTap> raw_energy;
  features::FrameSink* sink = &table;
  if (features_.normalize) {
    // The controls tell silence from speech by the log energy in its own units: taken before
    // the per-utterance normalisation the model's features go through.
    normalizing = std::make_unique<features::NormalizingSink>(features_.normalization, &table);
    raw_energy = std::make_unique<features::ColumnTap>("energy", normalizing.get());
    sink = raw_energy.get();
  }
  features::FeaturePipeline pipeline(features_, rate, source.name());
  std::vector<float> block(1 << 14);
  int64_t total = 0;
  while (const std::size_t n = source.Read(block.data(), block.size())) {
    pipeline.Push(block.data(), n, sink);
    total += static_cast<int64_t>(n);
  }
  // One frame lasts den/num s; anything shorter cannot carry even the first frame's interval.
  const int64_t one_frame = (static_cast<int64_t>(rate) * model_.frame_rate.den + model_.frame_rate.num - 1) /
                            model_.frame_rate.num;
  if (total < one_frame)
    Fail("{}: audio is {:.3f} s long, shorter than one frame ({:.3f} s at {} fps)", source.name(),
         static_cast<double>(total) / rate, static_cast<double>(model_.frame_rate.den) / model_.frame_rate.num,
         model_.fps());
  pipeline.Finish(sink);
  if (table.columns != model_.feature_columns)
    Fail("{}: the feature pipeline gives {} columns, the model was trained on {} other ones",
         source.name(), table.columns.size(), model_.feature_columns.size());
  AnimateScratch scratch;
  Eigen::VectorXd energy;
  Animation a = WithContext(source.name(), [&] {
    // The columns are the model's (checked above).
    energy = raw_energy ? raw_energy->values() : EnergyColumn(table.values);
    Emissions(table.values, scratch);
    table.values.resize(0, 0);  // the features are spent: decode from log_b alone
    return Decode(scratch);
  });
  a.energy = std::move(energy);
  a.samples = total;
  a.sample_rate = rate;
  return a;
}

Animation Animator::RunFeatures(const Eigen::MatrixXd& features, AnimateScratch& s) const {
  Emissions(features, s);
  Animation a = Decode(s);
  a.energy = EnergyColumn(features);
  return a;
}

Eigen::VectorXd Animator::EnergyColumn(const Eigen::MatrixXd& features) const {
  // Normalised features have lost the level that tells silence from speech.
  const std::vector<std::string>& columns = model_.feature_columns;
  const auto col = std::find(columns.begin(), columns.end(), "energy");
  if (col == columns.end() || features_.normalize) return {};
  return features.col(col - columns.begin());
}

void Animator::Emissions(const Eigen::MatrixXd& features, AnimateScratch& s) const {
  if (features.rows() == 0) Fail("no feature frames");
  if (features.cols() != model_.vocal.Dims())
    Fail("features have {} columns, the vocal HMM {}", features.cols(), model_.vocal.Dims());
  if (!features.allFinite()) Fail("features hold NaN or Inf");
  // In blocks of frames, so the density scratch is block x D rather than T x D.
  constexpr Eigen::Index kBlock = 4096;
  const Eigen::Index t_total = features.rows();
  s.log_b.resize(t_total, model_.vocal.States());
  for (Eigen::Index t0 = 0; t0 < t_total; t0 += kBlock) {
    const Eigen::Index n = std::min(kBlock, t_total - t0);
    s.block = features.middleRows(t0, n);
    emissions_.LogLikelihoods(s.block, s.block_log_b, s.emission);
    s.log_b.middleRows(t0, n) = s.block_log_b;
  }
}

Animation Animator::Decode(AnimateScratch& s) const {
  const hmm::GaussianHmm& vocal = model_.vocal;
  const Eigen::Index frames = s.log_b.rows();
  // TR-98-20 §2.3: the most probable facial state sequence under the vocal HMM...
  hmm::Viterbi(vocal.initial, vocal.transition, s.log_b, s.path, s.viterbi);
  // ... and the state posteriors, for the per-frame confidence (and the soft trajectory).
  hmm::ForwardBackward(vocal.initial, vocal.transition, s.log_b, s.posteriors, s.forward_backward);
  Animation a;
  a.frame_rate = model_.frame_rate;
  a.point_names = model_.face_space.point_names();
  a.states = s.path.states;
  a.confidence.resize(frames);
  for (Eigen::Index t = 0; t < frames; ++t)
    a.confidence(t) = s.posteriors.gamma(t, a.states[static_cast<std::size_t>(t)]);
  // The recursions' T-sized buffers are not needed by the trajectory: release them before its
  // block factors are allocated, to keep the peak low on long inputs.
  s.forward_backward = {};
  s.viterbi = {};
  s.log_b.resize(0, 0);
  // Eq. 3 through the facial outputs of those states.
  if (options_.soft)
    synthesizer_.RunSoft(s.posteriors.gamma, s.trajectory, s.positions);
  else
    synthesizer_.Run(a.states, s.trajectory, s.positions);
  // PCA coefficients are deviations from the mean face: scaling them scales the motion about it.
  if (options_.gain != 1.0) s.positions *= options_.gain;
  a.points = model_.face_space.ToPoints(s.positions);
  a.coefficients = s.positions;
  if (!a.points.allFinite() || !a.confidence.allFinite())
    Fail("the synthesised trajectory is not finite (ill-conditioned facial covariances)");
  return a;
}

}  // namespace vox::runtime
