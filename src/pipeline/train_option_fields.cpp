#include "pipeline/train_option_fields.h"

#include <string>

#include "hmm/baum_welch.h"
#include "synth/vocal_hmm.h"
#include "track/track_option_fields.h"

namespace vox::pipeline {
namespace {

using Options = TrainModelOptions;

// Generic, so one accessor reads a const options struct and writes a mutable one.
#define VOX_FIELD(member) [](auto& o) -> auto& { return o.member; }

TrainOptionField Negated(TrainOptionField f) {
  f.negated_flag = true;
  return f;
}

std::vector<TrainOptionField> MakeFields() {
  std::vector<TrainOptionField> fields = {
      PlainField<Options>("states", "--states",
                          "Initial (over-complete) facial HMM states; entropic training trims them (TR-98-20 "
                          "§3.1's 24-state HMM)",
                          VOX_FIELD(hmm.states)),
      NamedField<Options>("estimator", "--estimator",
                          "entropic (Brand's entropic prior, trimming and annealing: the point of TR-98-20) or ml "
                          "(conventional Baum-Welch, the paper's baseline)",
                          VOX_FIELD(hmm.estimator), hmm::EstimatorName, hmm::ParseEstimator, {"entropic", "ml"}),
      PlainField<Options>("seed", "--seed",
                          "Seed of every random choice of the HMM's start: same seed and clips, same model",
                          VOX_FIELD(hmm.seed)),
      PlainField<Options>("max_iterations", "--iterations",
                          "Most EM iterations; with 20 of annealing training usually converges well before 100",
                          VOX_FIELD(hmm.max_iterations)),
      PlainField<Options>("tolerance", "--tolerance",
                          "Stop when the log-posterior changes by at most this fraction at the final Z",
                          VOX_FIELD(hmm.tolerance)),
      PlainField<Options>("z_start", "--z-start",
                          "Entropic prior weight Z at iteration 0 (0: start as maximum likelihood)",
                          VOX_FIELD(hmm.z.z_start)),
      PlainField<Options>("z_final", "--z-final",
                          "Z after annealing (1: Brand's entropic prior)", VOX_FIELD(hmm.z.z_final)),
      PlainField<Options>("anneal_iterations", "--anneal-iterations",
                          "Iterations over which Z rises from z_start to z_final (the low end of the 20-50 the "
                          "estimator's derivation recommends)",
                          VOX_FIELD(hmm.z.anneal_iterations)),
      Negated(PlainField<Options>("trimming", "--no-trimming",
                                  "Parameter extinction and state trimming while Z > 0 (off: entropic MAP only)",
                                  VOX_FIELD(hmm.trimming))),
      PlainField<Options>("trim_interval", "--trim-interval",
                          "State trimming every this many iterations (each costs one forward pass per state)",
                          VOX_FIELD(hmm.trim_interval)),
      Negated(PlainField<Options>("covariance_prior", "--no-covariance-prior",
                                  "The entropic prior on the covariances too (off: ML Gaussians even when Z > 0)",
                                  VOX_FIELD(hmm.covariance_prior))),
      PlainField<Options>("variance_floor", "--variance-floor",
                          "Smallest facial covariance eigenvalue relative to the mean variance (1e-4: 1 % of a "
                          "typical s.d., keeps tiny states usable)",
                          VOX_FIELD(hmm.variance_floor)),
      NamedField<Options>("remap", "--remap",
                          "Vocal HMM outputs from the facial Viterbi path (hard, TR-98-20 §2.2) or the state "
                          "posteriors (soft, Voice Puppetry)",
                          VOX_FIELD(remap.mode), synth::RemapModeName, synth::ParseRemapMode, {"hard", "soft"}),
      PlainField<Options>("remap_variance_floor", "--remap-variance-floor",
                          "Smallest audio covariance eigenvalue per state, in global variances (1e-3 keeps "
                          "rare states from near-singular Gaussians)",
                          VOX_FIELD(remap.variance_floor)),
      PlainField<Options>("pca_variance", "--pca-variance",
                          "Fraction of the face's variance the PCA keeps (TR-98-20 §3: 98 %; the tail is "
                          "mostly tracker noise)",
                          VOX_FIELD(pca.variance_fraction)),
      PlainField<Options>("pca_max_components", "--pca-max-components",
                          "Most PCA components (0: no cap); bounds each state's covariance on short data",
                          VOX_FIELD(pca.max_components)),
  };
  TrainOptionField normalize = Negated(PlainField<Options>(
      "normalize_features", "--no-normalize-features",
      "Per-utterance normalisation of every audio feature (the mean, and the s.d. unless "
      "--no-normalize-variance), in training and in animate (the model records it): the level and a "
      "microphone's or room's fixed colouring drop out, and other voices, phones and noise keep the "
      "mouth moving with the speech (off: TR-98-20's absolute features)",
      VOX_FIELD(clips.features.normalize)));
  normalize.legacy = false;  // models trained before the option existed used absolute features
  fields.push_back(std::move(normalize));
  TrainOptionField variance = Negated(PlainField<Options>(
      "normalize_variance", "--no-normalize-variance",
      "With the mean, divide each audio feature by its per-utterance s.d. (cepstral mean and variance "
      "normalisation; never by less than half the training clips' median, so a steady hum is "
      "not blown up): a telephone band or noise that flattens the spectrum reads like the training "
      "speech again (off: the mean only)",
      VOX_FIELD(clips.features.normalization.variance)));
  variance.legacy = false;  // as DefaultVocalFeatures() had it before the option existed
  fields.push_back(std::move(variance));
  TrainOptionField denoise = Negated(PlainField<Options>(
      "denoise", "--no-denoise",
      "Suppress additive noise in the PLP bands and the energy before they are normalised: each "
      "band's noise tracked by minimum statistics over 1.5 s (Martin 2001) and subtracted with a "
      "-10 dB floor (Berouti et al. 1979), causally, so live input gets it too; the model records "
      "it and animate applies it. On the 80/20 split (three seeds) the clean speech, the telephone "
      "band and 10 dB noise follow by 0.01-0.015 of mouth_r better, 20 dB noise the same, pitch "
      "-4 st 0.01 worse; other talkers 0.622 -> 0.632 (docs/train-eval.md; off: as before)",
      VOX_FIELD(clips.features.features.noise.enabled)));
  denoise.legacy = false;  // models trained before the option existed had no noise suppression
  fields.push_back(std::move(denoise));
  TrainOptionField phonetic = PlainField<Options>(
      "phonetic", "--phonetic",
      "Add speaker-independent phonetic evidence to the vocal HMM's features: per frame, the "
      "posteriors of 15 viseme classes from pocketsphinx's phone-loop decode with its many-speaker "
      "en-us model (docs/train-eval.md). Other talkers' mouths follow better (grid-other r 0.56 -> 0.63; the "
      "default model has it), the training speaker's own voice worse (err +16 %), and animate runs ~30x "
      "real time with it instead of ~600x: off by default, for models of the voice they animate",
      VOX_FIELD(clips.features.phonetic));
  phonetic.legacy = false;  // models trained before the option existed had no phonetic stream
  fields.push_back(std::move(phonetic));
  TrainOptionField augment = PlainField<Options>(
      "augment", "--augment",
      "Perturbed copies of each clip's sound that the vocal HMM also learns from, the face kept: "
      "copies joined by ',', steps by '+' (speed=F with the tempo kept, band=LO-HI, rate=R, noise=SNR, "
      "reverb=RT60, mp3=KBPS, opus=KBPS; docs/train-eval.md). The default: Ko et al.'s 0.9 and 1.1 speed "
      "perturbation (other voices' pitch and vocal-tract length), pink noise at 15 dB and an 8 kHz "
      "recording; 'none': the clips alone",
      VOX_FIELD(clips.augment));
  augment.legacy = "none";  // models trained before the option existed heard the clips alone
  fields.push_back(std::move(augment));
  for (const OptionField<track::TrackVideoOptions>& f : track::TrackOptionFields())
    if (f.key != "init_points")  // the mesh's frame-0 placement belongs to one video, not to training
      fields.push_back(LiftField<Options>(f, VOX_FIELD(clips.track)));
  fields.push_back(PlainField<Options>(
      "max_frame_mismatch", "--max-frame-mismatch",
      "Most frames the video and its audio may disagree by and be mended (1: an audio track a few ms "
      "short or long)",
      VOX_FIELD(clips.max_frame_mismatch)));
  TrainOptionField checkpoint = PlainField<Options>(
      "checkpoint", "--checkpoint",
      "Folder for the job's checkpoint: the loaded clips once tracked, then the EM state after every "
      "iteration. Run the same command again after a stop (a killed rank, a node lost, a time limit) "
      "and it goes on from there, with the same model as a run that never stopped; another job's "
      "checkpoint is refused. Empty: none",
      VOX_FIELD(checkpoint));
  checkpoint.recorded = false;  // where the job keeps its state, not how the model was made
  fields.push_back(std::move(checkpoint));
  return fields;
}

#undef VOX_FIELD

}  // namespace

const std::vector<TrainOptionField>& TrainOptionFields() {
  static const std::vector<TrainOptionField> fields = MakeFields();
  return fields;
}

}  // namespace vox::pipeline
