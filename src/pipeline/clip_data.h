// One training or evaluation clip as the learner sees it (TR-98-20 §2.1, Figure 1): the face
// tracked through the video (registered points, one row per frame) and the audio features of the
// same clip at the video's frame rate, row t of both describing frame t.
//
//   ClipDataOptions options;                             // tracker and feature defaults
//   ClipData clip = LoadClip({"bbaf2n.mpg", ""}, options);
//   clip.points    // T x 2P registered [x_0, y_0, x_1, ...] (glossary.h)
//   clip.features  // T x F audio features, clip.feature_columns names them
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/collective.h"
#include "core/rational.h"
#include "core/mesh_edge.h"
#include "features/feature_pipeline.h"
#include "track/track_video.h"
#include "track/tracker.h"
#include "track/tracks.h"

namespace vox::pipeline {

struct ClipDataOptions {
  // The tracker's own defaults (TR-98-20 §2.1 spring mesh, 3 passes): training data should come
  // from the same tracker configuration users get from `voxface track`.
  track::TrackVideoOptions track;
  // Audio features for the vocal HMM. `fps` and `num_video_frames` are set per clip from the
  // video; the rest is the model's feature configuration (see DefaultVocalFeatures()).
  features::FeaturePipelineOptions features;
  // Largest disagreement, in frames, between the video's tracked frame count and the audio's
  // frame count that is silently mended (last audio row repeated, or extra rows dropped). One
  // frame is the rounding slack of an audio track that ends a few ms before or after the video
  // (GRID: 2.978 s audio against 3.000 s video); more means the streams are not one recording.
  int max_frame_mismatch = 1;
  // Perturbed copies of each clip's sound for training (augment/perturbation.h's recipe; "none":
  // only the clip itself). Their features go to ClipData::audio_copies; the face is the clip's.
  // Evaluation's test clips never use it. The default is TrainModelOptions'.
  std::string augment = "none";
  void Validate() const;  // throws vox::Error
};

// The feature configuration a model is trained with: the audio stage's default set
// (RASTA-PLP + LPC cepstra + log energy, TR-98-20 §2.1 "a mix of LPC and RASTA-PLP features")
// with deltas, because TR-98-20 §3 drives its vocal HMM with "PLP bands, and velocities thereof",
// their means removed and their spread scaled per utterance, so other voices and microphones
// sound like the training ones.
features::FeaturePipelineOptions DefaultVocalFeatures();

// The perturbed copies a model is trained with (ClipDataOptions::augment): speed perturbation
// by 0.9 and 1.1 with the tempo kept (Ko et al. 2015's factors), which moves pitch and formants
// together as another, shorter- or longer-throated voice would; pink noise at 15 dB SNR; an
// 8 kHz recording (nothing above 4 kHz). One lever per copy, each a condition users bring.
std::string DefaultAugmentation();

// Variance normalisation's floor, as a fraction of the training utterances' median s.d. of each
// column (features::NormalizationOptions::stddev_floor): a half, so an utterance is never scaled
// up more than 2x against typical speech. Noisy speech still is (on the 80/20 GRID split, pink
// noise at 10 dB: mouth_r 0.728 with a half, 0.730 with a quarter, 0.633 with the median itself),
// while a steady tone's near-constant columns stay near zero: a 220 Hz tone at 16 and 44.1 kHz
// gave the same motion with a half, and points 3.9 px apart with a quarter.
inline constexpr double kStddevFloorFraction = 0.5;

// What to read for one clip: the video (sound and, unless `tracks` is given, the face) and an
// optional tracks file made earlier or by another tool (track::ReadTracksFile's formats).
struct ClipInput {
  std::string video;
  std::string tracks;
  // What the clip says (text; empty: unknown): the phonetic stream is aligned to it
  // (phonetic/alignment.h), for a model that has the stream.
  std::string transcript = {};
};

struct ClipData {
  std::string name;              // the video path as given, for messages and provenance
  std::string tracks_file;       // the imported tracks file, or empty when tracked here
  Rational frame_rate{25, 1};  // the video's frame rate
  std::vector<std::string> point_names;
  std::vector<MeshEdge> mesh_edges;  // the tracker's springs (template edges on import)
  Eigen::MatrixXd points;        // T x 2P registered coordinates, pixels (Tracks::rx, ry)
  Eigen::MatrixXd image_points;  // T x 2P image coordinates, pixels (Tracks::x, y)
  Eigen::VectorXd confidence;    // T: mean point confidence per frame
  Eigen::MatrixXd features;      // T x F, same T as points
  std::vector<std::string> feature_columns;
  // One T x F matrix per copy of ClipDataOptions::augment, in recipe order: the features of the
  // perturbed sound, row t still frame t of the video.
  std::vector<Eigen::MatrixXd> audio_copies;
  std::vector<std::string> audio_copy_names;  // the copies' recipes ("speed=0.9")
  // The per-column s.d. floors LoadClips found for variance normalisation (empty when the
  // options gave them or do not normalise the variance); TrainModel records them in the model.
  std::vector<double> stddev_floor;
  // f0 (Hz) of the clip's voiced 10 ms analysis frames (features/voice_pitch.h): TrainModel
  // records the training speaker's median, which VTLN compares an input's with.
  std::vector<double> voiced_f0;
  int audio_frames = 0;          // rows the audio gave before trimming/padding to T

  int frames() const { return static_cast<int>(points.rows()); }
  double fps() const { return frame_rate.value(); }
};

// Tracks (or imports), extracts features, aligns the two. With variance normalisation and no
// floors given, the floors come from this clip alone (LoadClips finds them from all its clips).
// Every error names the clip: a video
// without an audio track, audio too short to analyse, no face found, a tracks file of another
// length, audio and video more than max_frame_mismatch frames apart.
ClipData LoadClip(const ClipInput& input, const ClipDataOptions& options);

// The clips' video frames as their containers state them (duration x fps where the count is
// not stored), read from the headers alone: for checks before hours of tracking. Throws
// vox::Error naming a clip that does not open.
long CountClipFrames(const std::vector<ClipInput>& inputs);
// The same with a tracker built once by the caller (used when input.tracks is empty).
ClipData LoadClip(const ClipInput& input, const ClipDataOptions& options, const track::Tracker* tracker);

// Called after each clip with its index and data, e.g. for progress lines.
using ClipProgress = std::function<void(size_t index, size_t count, const ClipData& clip)>;

// LoadClip on each input in order; all clips must share the frame rate, the point names and the
// feature columns (vox::Error naming the first clip that differs). Every clip is then brought
// into the first clip's head-fixed frame (AlignToFace on its mean face): each clip's registered
// points are relative to its own frame-0 head pose, and a head that sits a few pixels elsewhere
// in another recording would otherwise dominate the face space with between-clip offsets. Then
// every clip is re-centred on the first clip's mean face (RecentreOnFace), for the offsets that
// no head pose explains.
// Under MPI (`ranks` of several processes) each rank loads its share of the clips and every rank
// returns them all, the same bytes as one process loads; `progress` is then called on rank 0 as
// any rank's clip finishes (its index counts them all; the clip is rank 0's latest).
std::vector<ClipData> LoadClips(const std::vector<ClipInput>& inputs, const ClipDataOptions& options,
                                const ClipProgress& progress = {}, const Collective& ranks = SingleProcess());

// Each clip followed by one clip per audio copy (the same face, the copy's features, named
// "clip [recipe]"): what the audio side of training learns from (the vocal remap, eval's ridge
// and discriminative rows); the face side learns from the clips alone.
std::vector<ClipData> WithAudioCopies(const std::vector<ClipData>& clips);

// The clip's mean registered face (1 x 2P).
Eigen::RowVectorXd MeanFace(const ClipData& clip);
// Maps the clip's registered points by the least-squares similarity (track::FitSimilarity) that
// takes its mean face's head-stable points (eye corners, nose: the template's `stable` points or
// ibug68::StableIndices of a 68-point set; all points when neither is present) onto those of
// `reference` (1 x 2P).
void AlignToFace(const Eigen::RowVectorXd& reference, ClipData* clip);
// Shifts every frame of the clip's registered points by one constant so that its mean face is
// `reference` (1 x 2P): the model learns each clip's motion about its own rest face. Why: the
// tracker places a clip's points from that clip's first frame, so a point's rest position lands
// 1-3 px apart from clip to clip (GRID s1, after AlignToFace: 31.8 px^2 summed variance of the
// clip means against 2.95 px^2 of motion within the clips). Left in, those offsets are most of
// the face space: the PCA, the HMM's states and Err all follow clip identity, which audio cannot
// predict, instead of speech. The price is each clip's true mean expression, a fraction of a
// pixel between clips of similar speech.
void RecentreOnFace(const Eigen::RowVectorXd& reference, ClipData* clip);

// Registered coordinates as one T x 2P face-vector matrix [rx_0, ry_0, rx_1, ry_1, ...].
Eigen::MatrixXd RegisteredPoints(const track::Tracks& tracks);
// Image coordinates in the same layout.
Eigen::MatrixXd ImagePoints(const track::Tracks& tracks);


}  // namespace vox::pipeline
