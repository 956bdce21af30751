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
  void Validate() const;  // throws vox::Error
};

// The feature configuration a model is trained with: the audio stage's default set
// (RASTA-PLP + LPC cepstra + log energy, TR-98-20 §2.1 "a mix of LPC and RASTA-PLP features")
// with deltas, because TR-98-20 §3 drives its vocal HMM with "PLP bands, and velocities thereof",
// their means removed per utterance so other voices and microphones sound like the training ones.
features::FeaturePipelineOptions DefaultVocalFeatures();

// What to read for one clip: the video (sound and, unless `tracks` is given, the face) and an
// optional tracks file made earlier or by another tool (track::ReadTracksFile's formats).
struct ClipInput {
  std::string video;
  std::string tracks;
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
  int audio_frames = 0;          // rows the audio gave before trimming/padding to T

  int frames() const { return static_cast<int>(points.rows()); }
  double fps() const { return frame_rate.value(); }
};

// Tracks (or imports), extracts features, aligns the two. Every error names the clip: a video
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
std::vector<ClipData> LoadClips(const std::vector<ClipInput>& inputs, const ClipDataOptions& options,
                                const ClipProgress& progress = {});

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
