// `voxface train`: from synchronised speech video to a VoxfaceModel (TR-98-20 §2, Figure 1):
//   clips -> tracked registered points + audio features (clip_data.h)
//         -> PCA face space keeping 98 % of the variance (TR-98-20 §3)
//         -> observations [y, dy] per clip (eq. 3)
//         -> facial HMM, entropic Baum-Welch from an over-complete start (§2.2)
//         -> vocal HMM: the facial state machine with audio outputs (§2.2, Figure 3)
//         -> model with mesh, reference frame and provenance.
//
//   TrainModelOptions options;                 // 24 states, entropic, hard remap, seed 1
//   TrainedModel t = TrainModel(LoadClips(inputs, options.clips), options);
//   model::SaveModel(t.model, "face.vxf");
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "face/pca.h"
#include "hmm/baum_welch.h"
#include "hmm/hmm_diagnostics.h"
#include "model/voxface_model.h"
#include "pipeline/clip_data.h"
#include "synth/vocal_hmm.h"

namespace vox::pipeline {

struct TrainModelOptions {
  // Tracker and audio features; the features default to DefaultVocalFeatures().
  ClipDataOptions clips = [] {
    ClipDataOptions o;
    o.features = DefaultVocalFeatures();
    o.augment = DefaultAugmentation();
    return o;
  }();
  // 98 % of the variance, TR-98-20 §3 (the face stage's default).
  face::PcaOptions pca;
  // 24 states, entropic, seed 1: TR-98-20 §3.1's "24-state entropically estimated HMM".
  hmm::TrainOptions hmm;
  // Hard (Viterbi path) remap as in TR-98-20 §2.2; soft is Voice Puppetry's.
  synth::VocalRemapOptions remap;
  // A folder where the job keeps its loaded clips and EM's state after every iteration
  // (pipeline/checkpoint.h), so a job stopped part way and run again goes on from there and
  // ends with the same model. Empty: none. Not recorded in the model (where, not what).
  std::string checkpoint;
  void Validate() const;  // throws vox::Error
};

// Everything training produced, beyond the model itself, for reports and tests.
struct TrainedModel {
  model::VoxfaceModel model;
  hmm::TrainingReport report;      // per-iteration history of the facial HMM
  hmm::HmmDiagnostics diagnostics; // facial HMM on its training observations
  int frames = 0;                  // training frames over all clips
};

// The facial-HMM stage alone, shared by train and by eval's conventional baseline: observations
// of every clip in `space`, then TrainHmm. Throws vox::Error when the clips hold fewer frames
// than `options.states`.
std::vector<Eigen::MatrixXd> FacialObservations(const face::FaceSpace& space,
                                                const std::vector<ClipData>& clips);
hmm::TrainResult TrainFacialHmm(const std::vector<Eigen::MatrixXd>& observations,
                                const hmm::TrainOptions& options,
                                const hmm::ProgressCallback& progress = {},
                                const Collective& ranks = SingleProcess(),
                                hmm::EmCheckpoint* checkpoint = nullptr);

// Audio feature matrices and clip names, in clip order.
std::vector<Eigen::MatrixXd> ClipFeatures(const std::vector<ClipData>& clips);
std::vector<std::string> ClipNames(const std::vector<ClipData>& clips);

// Trains the model from loaded clips (LoadClips with options.clips). Deterministic: the same
// clips and options (seed included) give the same model. Under MPI every rank calls it with all
// the clips and gets the same model, whatever the number of ranks (EM is shared among them:
// hmm/baum_welch.h); `checkpoint` saves EM's state each iteration and resumes from it.
TrainedModel TrainModel(const std::vector<ClipData>& clips, const TrainModelOptions& options,
                        const hmm::ProgressCallback& progress = {}, const Collective& ranks = SingleProcess(),
                        hmm::EmCheckpoint* checkpoint = nullptr);

// The provenance JSON written into every model: clips (video, tracks file, frames), options,
// diagnostics, and the data credit found next to the clips (an ATTRIBUTION.md in a clip's
// folder or its parent, as the shared GRID subset has).
nlohmann::json TrainingProvenance(const std::vector<ClipData>& clips, const TrainModelOptions& options,
                                  const TrainedModel& trained);

// The data credit for these clips: the text of each distinct ATTRIBUTION.md found in a clip's
// folder or its parent (empty when there is none).
std::vector<std::string> DataCredits(const std::vector<ClipData>& clips);

// Options back from a model's provenance (what eval needs to retrain a baseline the same way):
// states, seed, iteration and annealing settings, remap. Throws vox::Error on a model without them.
TrainModelOptions OptionsFromProvenance(const nlohmann::json& provenance);
// The training clips listed in a model's provenance.
std::vector<ClipInput> ClipsFromProvenance(const nlohmann::json& provenance);

}  // namespace vox::pipeline
