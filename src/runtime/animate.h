// The production pathway of TR-98-20 Figure 1 (§2.3): new audio -> features at the model's frame
// rate -> vocal HMM Viterbi state sequence (+ posteriors) -> eq. 3 trajectory through the facial
// output Gaussians -> PCA back to named point positions per frame.
//
//   const model::VoxfaceModel model = model::LoadModel("default.vxf");
//   const runtime::Animator animator(model, {});
//   runtime::Animation a = animator.Run(*audio::OpenAudio("speech.wav", animator.open_options()));
//   a.points.row(t)  // [x_0, y_0, x_1, y_1, ...] in the model's registered-face pixels
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/progress.h"
#include "core/rational.h"
#include "audio/audio_source.h"
#include "features/feature_pipeline.h"
#include "features/frame_sink.h"
#include "hmm/gaussian_hmm.h"
#include "model/voxface_model.h"
#include "runtime/fmllr.h"
#include "synth/trajectory_solver.h"

namespace vox::runtime {

// See AnimateOptions::phonetic_weight.
inline constexpr double kDefaultPhoneticWeight = 1.0;

struct AnimateOptions {
  // true: the posterior-weighted (Voice Puppetry) trajectory of algorithms.md §2 step 4; false:
  // eq. 3 over the Viterbi state sequence, as TR-98-20 §2.3 synthesises. Soft by default: it
  // follows the real mouth better than the hard path in every condition measured (the training
  // speaker's clean held-out clips 0.831 -> 0.840, telephone 0.801 -> 0.810, 10 dB noise 0.728 ->
  // 0.744, other talkers 0.538 -> 0.557; docs/train-eval.md "The best row"), at err within 0.002.
  bool soft = true;
  // The trajectory solver's ridge (0 = eq. 3 exactly; trained covariances are PD).
  synth::TrajectoryOptions trajectory;
  // Scale of the synthesised motion about the model's rest face (its mean face): 1 gives the
  // motion as learned. Above 1 exaggerates it, the "strength" slider of Audio2Face-style
  // tools, for faces whose recorded motion is small against the rig that shows it. Applied in
  // the PCA space, so timing and states are untouched. In (0, 10]: past 10 a trained face
  // turns into a caricature.
  double gain = 1.0;
  // Vocal-tract-length normalisation (runtime/warp.h): every frequency of the input scaled by
  // `warp` before analysis. In [0.8, 1.25], the range of adult voices. 1: the warp a model
  // adapted by `voxface adapt` stores (voice_adaptation.h), none for others.
  double warp = 1.0;
  // true: the warp is chosen from the first kAdaptSeconds of the input (PitchWarp: its median
  // pitch against the training speaker's), then an fMLLR transform of the features estimated on
  // them (runtime/fmllr.h); `warp` and a transform `voxface adapt` stored are then ignored.
  bool adapt = false;
  // true: each frame's features normalised by the audio so far (features/running_normalizer.h,
  // kRunningMemorySeconds), as a live stream must be, instead of by the whole utterance's.
  bool running_normalization = false;
  // For a model trained with the phonetic stream (train --phonetic): true uses it; false leaves
  // it out, each state's audio Gaussian marginalised to the acoustic features (exact), and runs
  // ~20x faster (no phone-loop decode) at the accuracy of a model trained without it. Ignored
  // for models without the stream.
  bool phonetic = true;
  // The phonetic stream's weight in the emissions, in [0, 1]: log b = (1 - w) log b(acoustic) +
  // w log b(acoustic, phonetic), the stream exponent of multi-stream HMMs. 0 is `phonetic`
  // false (without the decode's cost).
  double phonetic_weight = kDefaultPhoneticWeight;
  // What the speech says, when known (lipsync --dialogFile, animate --transcript): the phonetic
  // stream aligns the audio to these words instead of a free phone loop (phonetic::Transcript).
  // Models without the stream cannot use it (logged).
  std::string transcript{};
  void Validate() const;
};

// The model as an Animator with `options` uses it: validated, and without its phonetic stream
// (each vocal state's Gaussian marginalised to the acoustic features, exact) when the options
// leave the stream out. For scoring a model's rows on the features that Animator computes.
model::VoxfaceModel ModelFor(const model::VoxfaceModel& model, const AnimateOptions& options);

// The stages Animator::Run reports besides the phone decode's.
inline constexpr std::string_view kAnalyseStage = "analysing", kSynthesiseStage = "synthesising";

// The running normalisation's memory: 5 s, a few sentences (running_normalizer.h).
inline constexpr double kRunningMemorySeconds = 5.0;

// The input VTLN adaptation listens to: a minute holds every phone class many times over, and
// the search stays a small fraction of an hour's animation.
inline constexpr double kAdaptSeconds = 60.0;

struct Animation {
  Rational frame_rate{25, 1};            // the model's frame rate; frame t is at t * den / num s
  std::vector<std::string> point_names;  // P names, the order of the point columns
  std::vector<int> states;               // T vocal-HMM Viterbi states
  Eigen::VectorXd confidence;            // T: P(s_t = states[t] | audio), forward-backward
  Eigen::MatrixXd points;                // T x 2P: [x_0, y_0, x_1, y_1, ...] per frame, pixels
  Eigen::MatrixXd coefficients;          // T x K: the face-space trajectory (gain applied)
  // T: the audio's log energy per frame (dB, the features' "energy" column, before any
  // per-utterance normalisation) for telling speech from silence in the controls; empty when the
  // model's features have no energy column.
  Eigen::VectorXd energy;
  // The `energy` of digital silence through the same pipeline (its dither floor), so the controls
  // can tell silence from quiet speech in absolute terms; -inf when there is no energy column.
  double silence_energy = -std::numeric_limits<double>::infinity();
  // T: how periodic the sound is around each frame (features::FramePeriodicity, [0, 1]), so the
  // controls can tell a breath from speech; empty when animated from features alone or when the
  // model has no energy column (then nothing reads it: every frame is voiced).
  Eigen::VectorXd periodicity;
  int64_t samples = 0;                   // audio samples analysed
  int sample_rate = 0;                   // their rate

  int frames() const { return static_cast<int>(points.rows()); }
  double time(int64_t frame) const {
    return static_cast<double>(frame) * static_cast<double>(frame_rate.den) / static_cast<double>(frame_rate.num);
  }
  // Declared here and defined in animate.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  Animation();
  Animation(const Animation&);
  Animation(Animation&&) noexcept;
  Animation& operator=(const Animation&);
  Animation& operator=(Animation&&) noexcept;
  ~Animation();
};

// Caller-owned buffers, so that decoding many clips allocates each only once.
struct AnimateScratch {
  Eigen::MatrixXd log_b;                      // T x N emission log-likelihoods (Emissions, Decode)
  Eigen::MatrixXd block, block_log_b, emission;  // one block of frames' features and densities
  Eigen::MatrixXd block_acoustic, block_acoustic_log_b;  // the same without the phonetic stream
  Eigen::MatrixXd rows;                       // N x block: the block's log_b, a frame per column
  // Declared here and defined in animate.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  AnimateScratch();
  AnimateScratch(const AnimateScratch&) = delete;
  AnimateScratch(AnimateScratch&&) noexcept;
  AnimateScratch& operator=(const AnimateScratch&) = delete;
  AnimateScratch& operator=(AnimateScratch&&) noexcept;
  ~AnimateScratch();
};

struct MotionBlock;  // motion_decoder.h

// Receives Animator::RunBlocks' motion: what is known of it as a whole, then its frames block
// after block, in order, each final, then the end. An exception a call throws leaves RunBlocks.
class AnimationSink {
 public:
  virtual ~AnimationSink() = default;
  // `head`: the Animation without its per-frame motion (states, confidence, points and
  // coefficients empty): frame rate, point names, every frame's energy and periodicity, the
  // silence energy, the samples; `frames` the number of frames to come.
  virtual void Begin(const Animation& head, std::int64_t frames) = 0;
  virtual void Block(const MotionBlock& block) = 0;
  virtual void End() = 0;
};

// Offline animation's window (MotionDecoder): a frame is final once 250 frames (10 s at 25 fps)
// after it have been decoded, when the truncated future's influence on it has fallen to
// rounding (docs/live.md "Offline"), and frames leave 1000 at a time, so each backward pass
// serves 1000 frames for 1250 frames' work. An input up to 1250 frames (50 s) is decided whole:
// the whole-utterance recursions and eq. 3 exactly.
inline constexpr int kOfflineLag = 250, kOfflineBlock = 1000;

class Animator {
 public:
  // Validates the model (throws vox::Error naming the inconsistency), keeps a copy of it and
  // precomputes the vocal emission densities and the facial trajectory blocks.
  Animator(const model::VoxfaceModel& model, const AnimateOptions& options);
  // Declared here and defined in animate.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  Animator(const Animator&);
  Animator(Animator&&) noexcept;
  Animator& operator=(const Animator&);
  Animator& operator=(Animator&&) noexcept;
  ~Animator();

  // The feature pipeline options of the model (its feature configuration at its fps).
  const features::FeaturePipelineOptions& feature_options() const { return features_; }
  // How to open audio for it (16 kHz mono).
  audio::OpenAudioOptions open_options() const { return {}; }

  // Reads `source` to the end. Throws vox::Error naming the source when it is shorter than one
  // video frame, or when its sample rate or feature columns differ from the model's. `progress`
  // hears kAnalyseStage, the phone decode (phonetic::kPhoneStage) and kSynthesiseStage, each in
  // the motion's frames (the analysis's total 0 when the source does not know its length).
  Animation Run(audio::AudioSource& source, const ProgressReporter& progress = {}) const;
  // Run's motion handed to `sink` block by block as it is made (kOfflineLag, kOfflineBlock), not
  // held whole: the features (T x D, normalised by the whole utterance) and the frames in the
  // window are all it keeps. Errors as Run's; kSynthesiseStage is told per block.
  void RunBlocks(audio::AudioSource& source, AnimationSink& sink, const ProgressReporter& progress = {}) const;
  // The model's features of `source` as Run analyses them (T x D, the warp or the adaptation
  // applied): for scoring other paths on the same front end (eval --adapt).
  Eigen::MatrixXd Features(audio::AudioSource& source) const;
  // The warp VTLN chooses for these samples (at the analysis rate): PitchWarp of their median
  // voiced f0 (*f0_hz) against the model's reference_f0_hz. 1 when they hold no voiced frame.
  // Throws vox::Error for a model trained before the reference pitch was recorded.
  double ChooseWarp(const std::vector<float>& samples, const std::string& name, double* f0_hz = nullptr) const;
  // From features already at the model's frame rate (T x D, the model's feature columns).
  Animation RunFeatures(const Eigen::MatrixXd& features, AnimateScratch& scratch) const;
  // The two halves of RunFeatures: emission log-likelihoods into scratch.log_b, then decoding
  // and synthesis from them (the same back half as Run's: MotionDecoder over kOfflineLag).
  void Emissions(const Eigen::MatrixXd& features, AnimateScratch& scratch) const;
  Animation Decode(AnimateScratch& scratch) const;
  // The model as this animator uses it (ModelFor), and Animation::silence_energy.
  const model::VoxfaceModel& model() const { return model_; }
  double silence_energy() const { return silence_energy_; }
  // The energy column of features in the model's columns (Animation::energy), empty without one.
  Eigen::VectorXd EnergyColumn(const Eigen::MatrixXd& features) const;

 private:
  friend class AnimationStream;  // runtime/stream.h: the same model, densities and solver, frame by frame
  friend class MotionDecoder;    // runtime/motion_decoder.h: the back half both share
  struct Extracted;
  // Samples at `rate` in one frame of the model (rounded up): the shortest input it animates.
  int64_t OneFrame(int rate) const;
  // The model's features of `source` under `warp` on the input's frame grid, with the raw log
  // energy when they are normalised; throws naming the source when it is shorter than a frame.
  Extracted Extract(audio::AudioSource& source, double warp, const ProgressReporter& progress) const;
  // The acoustic columns through fMLLR (runtime/fmllr.h): with `adapt`, a transform estimated on
  // the input's first kAdaptSeconds (none under FmllrOptions::min_frames); else the one `voxface
  // adapt` stored in the model, if any.
  void AdaptFeatures(Eigen::MatrixXd* features, const std::string& name) const;
  // Extract under the warp the options and the model give (chosen from the input with adapt).
  Extracted Analyse(audio::AudioSource& source, const ProgressReporter& progress = {}) const;
  // The emission log-likelihoods of features' rows [t0, t0 + n) into s.block_log_b (n x N).
  void EmissionsBlock(const Eigen::MatrixXd& features, Eigen::Index t0, Eigen::Index n, AnimateScratch& s) const;
  // An Animation with this model's frame rate and point names and nothing else: a head.
  Animation Head() const;
  // The back half over every frame, from `features` (T x D) or, when null, from s.log_b.
  void DecodeBlocks(const Eigen::MatrixXd* features, const std::string& name, AnimateScratch& s,
                    AnimationSink& sink, const Animation& head, const ProgressReporter& progress) const;
  model::VoxfaceModel model_;
  AnimateOptions options_;
  features::FeaturePipelineOptions features_;
  hmm::EmissionModel emissions_;
  // The acoustic features' marginal densities, when the phonetic stream is weighted below 1.
  std::optional<hmm::EmissionModel> acoustic_emissions_;
  Eigen::Index acoustic_dims_ = 0;
  synth::TrajectorySynthesizer synthesizer_;
  double silence_energy_ = -std::numeric_limits<double>::infinity();  // Animation::silence_energy
  std::optional<FeatureTransform> stored_transform_;                 // `voxface adapt`'s fMLLR
};

}  // namespace vox::runtime
