// One call from a video file to registered tracks, by any tracker backend (track/tracker.h):
// what `voxface track` and training call. The options carry every backend's settings; `tracker`
// picks the one that runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "track/dlib/dlib_landmarks.h"
#include "track/mesh/face_init.h"
#include "track/dlib/landmark_tracker.h"
#include "track/mesh/mesh_tracker.h"
#include "track/dlib/rts_smoother.h"
#include "track/tracks.h"

namespace vox::track {

// The `hybrid` backend: the paper's spring mesh of SSD trackers (TR-98-20 §2.1) on the 68
// landmark points, each node also pulled toward its landmark fit (mesh_tracker.h PointPrior):
// SSD for frame-to-frame sub-pixel motion, the landmark fits for no drift and the lip contour.
struct HybridOptions {
  // Pull of a landmark fit, as the s.d. (in inter-ocular distances) of its error: 0.01 IOD
  // (0.6 px on GRID) is about the smoothed fits' error on known motion, so where a patch sees
  // the feature well the SSD term (σ 8 gray levels over a 17x17 patch) dominates.
  double prior_sd_iod = 0.01;
  // Pull toward the smoothed fits (true) or the raw per-frame ones.
  bool smoothed_prior = true;
  void Validate() const;
};

struct TrackVideoOptions {
  // Backend (TrackerNames(): mesh, dlib, hybrid, import). dlib is the default: on GRID it reads
  // 95-104 % of a known 2-4 px lip parting (the mesh, lips on a*: 79-83 %; on grey: 26-36 %),
  // its lip opening follows speech best (r 0.708 over 100 clips; mesh 0.680) and it gives all 68
  // points (docs/landmarks.md, docs/tracking.md).
  std::string tracker = "dlib";
  // mesh (and hybrid's mesh): the spring mesh's settings and its initialisation.
  TrackOptions track;
  InitOptions init;
  // points.json for frame 0 (name -> [x, y]); empty: automatic initialisation. mesh only.
  std::filesystem::path init_points;
  // dlib and hybrid: the landmark model, the detect-then-follow loop and the smoother.
  LandmarkModelOptions landmarks;
  LandmarkTrackOptions follow;
  SmootherOptions smoother;
  // false: the raw per-frame fits, unsmoothed (for comparisons; jitter ~0.2 px).
  bool smooth = true;
  HybridOptions hybrid;
  // import: a tracks file made earlier or by another tool (OpenFace 2.0 CSV or a points CSV,
  // track/tracks_import.h), read in place of tracking the video.
  std::filesystem::path import_file;
  void Validate() const;  // throws vox::Error
};

// Tracks `path` with options.tracker. Errors name the video: OpenVideo's (missing, corrupt, no
// video stream), "no frames", no face found, a missing landmark model (install libdlib-data).
Tracks TrackVideo(const std::string& path, const TrackVideoOptions& options);

// The mesh's start, without tracking: the frame (0 unless frame 0 has no face and a later one
// within InitOptions::search_frames does) and the template's points on it.
struct StartPoints {
  int frame = 0;
  std::vector<cv::Point2d> points;
};
StartPoints InitialPoints(const std::string& path, const TrackVideoOptions& options);

}  // namespace vox::track
