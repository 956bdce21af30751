// `voxface eval`: how well a model reconstructs the tracked facial motion of held-out clips,
// TR-98-20 §3.1's table plus three baselines. Rows (all end as registered points, T x 2P):
//   state_sequence      facial Viterbi path of the TRUE motion's [y, dy] -> eq. 3 -> points
//                       ("most probable state sequence of the ground truth motion")
//   vocal               the animate pipeline from the clip's audio ("the vocal track")
//   action_units        least-squares action-unit coding of the true motion, reconstructed
//                       ("a minimum squared error coding ... via action unit activations")
//   rest_face           the model's mean face on every frame: what doing nothing scores
//   vocal_conventional  the vocal pipeline with an ML-trained (conventional Baum-Welch) facial
//                       HMM from the same start, clips, face space and remap (§3.1's comparison,
//                       "conventionally trained from the same initialization")
//   vocal_conventional_random
//                       the same with ML Baum-Welch from a random, fully connected start
//                       (hmm::Initialisation::kRandom, same states and seed, no trimming): the
//                       textbook conventional HMM, the likelier kind behind §3's 1.03 bits
//   ridge               frame-wise ridge regression, audio features with +-k frames of context
//                       -> PCA face vector, tuned by leave-clips-out CV on the training clips
//   vocal_discriminative  the vocal path with ridge-regressed state posteriors (±k frames of
//                       audio) as its emissions in place of the audio Gaussians
//                       (pipeline/discriminative_vocal.h): decoding with the ridge's context
// The three baselines are trained here from the training clips the model's provenance lists
// (re-tracked with the recorded options), so the model file carries only the model itself.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/metrics.h"
#include "eval/ridge.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"
#include "pipeline/clip_data.h"

namespace vox::pipeline {

struct EvaluateOptions {
  // The trajectory and decoding options of `voxface animate` (hard Viterbi synthesis, eq. 3).
  runtime::AnimateOptions animate;
  // Metric point names; MetricsFor() picks them for the model's point set.
  eval::MetricsOptions metrics;
  // The ridge baseline's CV grid (eval/ridge.h defaults: k in 0..8, lambda 1e-4..1e3, 5 folds).
  eval::RidgeOptions ridge;
  // false: only the rows that need no training clips (state_sequence, vocal, action_units), for
  // a model whose training clips are not at hand; true adds the three baselines.
  bool baselines = true;
  // One row `vocal_live_lagL` per lag: each test clip's audio through the live runtime
  // (runtime/stream.h: fixed-lag decoding, running normalisation, no phonetic stream) with that
  // lag, for the accuracy a look-ahead costs (docs/live.md). Empty: none.
  std::vector<int> live_lags;
  // Told each clip as it is loaded (EvaluateModelOnVideos): "loading test clips", then "loading
  // training clips" for the baselines.
  ProgressReporter progress;
  void Validate() const;  // throws vox::Error
};

// Metric options naming the eye corners and lip mid-points of this point set: the template's
// names (which the 68-point set shares for the eye corners), and for a 68-point set the inner
// lip mid-points (62, 66) as the mouth opening.
eval::MetricsOptions MetricsFor(const std::vector<std::string>& point_names);

struct EvaluationRow {
  std::string name;
  eval::TrajectoryMetrics metrics;  // pooled over the test clips
};

struct EvaluationReport {
  std::vector<std::string> clips;   // test clips, in order
  long frames = 0;
  std::vector<EvaluationRow> rows;  // in the order of the header comment
  // H(S | audio) / T of the vocal HMM on the test audio (algorithms.md §4.1, TR-98-20 §3's
  // "entropy rate" of the predicted state sequence), entropic model and conventional baselines
  // (k-means start, random start).
  double entropy_rate_entropic_bits = 0;
  double entropy_rate_conventional_bits = 0;
  double entropy_rate_conventional_random_bits = 0;
  bool has_conventional = false;  // both conventional baselines (and ridge) were run
  // Branching factor of the facial state machine (algorithms.md §4.2, TR-98-20 §3.1's 2.19),
  // and the same for the conventional models.
  double perplexity = 0;
  double perplexity_conventional = 0;
  double perplexity_conventional_random = 0;
  int states = 0, states_conventional = 0, states_conventional_random = 0;
  int ridge_context = 0;
  double ridge_lambda = 0;
  int discriminative_context = 0;  // the vocal_discriminative row's CV choice
  double discriminative_lambda = 0;

  // {"rows": {ROW: {METRIC: value}},
  //  "entropy_rate_bits": {"entropic", "conventional", "conventional_random"},
  //  "perplexity": p, ...extras (clips, frames, states, ridge choice)}.
  nlohmann::json ToJson() const;
  // The same numbers as a fixed-width table for the terminal.
  std::string Table() const;
};

// Evaluates `model` on the test clips (loaded with the model's feature configuration; each is
// aligned to the model's mean face and re-centred on it, AlignToFace and RecentreOnFace). `train`
// holds the model's training clips for the baselines (ignored when options.baselines is false).
EvaluationReport EvaluateModel(const model::VoxfaceModel& model, const std::vector<ClipData>& test,
                               const std::vector<ClipData>& train, const EvaluateOptions& options);

// Loads test clips and (for the baselines) the provenance's training clips with the model's
// recorded tracking and feature options, then EvaluateModel. Clip progress goes to LogInfo.
EvaluationReport EvaluateModelOnVideos(const model::VoxfaceModel& model,
                                       const std::vector<ClipInput>& test,
                                       const EvaluateOptions& options);

}  // namespace vox::pipeline
