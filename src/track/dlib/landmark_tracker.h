// Raw per-frame 68-point fits through a video (the `dlib` backend's first stage): detect the
// face on the first frame and again only when it is lost, the picture cuts, the fit degrades or
// a periodic check disagrees; otherwise run the shape predictor in the box carried over from
// the previous frame's fit, so detection stays rare (it costs ~5x a fit). Chunks of frames are
// fitted in parallel.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "track/dlib/dlib_landmarks.h"
#include "track/frame_source.h"

namespace vox::track {

struct LandmarkTrackOptions {
  // Frames between detector checks of the tracked face (one second at 25 fps): the search runs
  // only around the tracked box, so a check costs ~1/3 of a full-frame detection.
  int verify_interval = 25;
  // A check whose best detection overlaps the tracked box less than this (intersection over
  // union) resets the box to the detection: the carried box has drifted off the face.
  double verify_iou = 0.5;
  // A fit whose shape departs from the shape at the last detection by more than this RMS
  // (after a similarity, in face-box widths) is degraded: detect again and refit. Speech moves
  // the mouth by ~0.03 box widths RMS over the 68 points; a fit on a non-face or a face half
  // out of frame goes well beyond 0.1.
  double max_shape_residual = 0.1;
  // How far the carried box moves each frame toward where the last fit puts it (1 = all the way).
  // Full gain lets box and fit feed on each other's noise (on an ambiguous face they alternate
  // between two fits); 0.3 lags a head moving 1 px/frame by ~2 px, which the predictor, trained
  // on detector boxes ~10 % off, does not notice.
  double box_gain = 0.3;
  // Mean absolute gray-level change over the face box (frame at 1/4 size) above which the
  // picture has cut (a join of two clips, a camera switch): detect again. Talking moves it by
  // ~2-5 levels at 25 fps.
  double cut_threshold = 14;
  // The video is fitted in chunks of this many frames (10 s at 25 fps), each starting with a
  // detection, so that chunks can be fitted in parallel; a chunk costs one extra detection
  // (~1/500 of its fits' time). The chunking never depends on `threads`: any thread count gives
  // the same fits. Large frames get shorter chunks (~100 MB of frames in flight).
  int chunk_frames = 250;
  // Workers fitting chunks while the calling thread decodes (1: all on the calling thread).
  int threads = 2;
  void Validate() const;  // throws vox::Error
};

// What the fits found, per frame (0-based frames, glossary.h).
struct RawLandmarks {
  std::vector<double> time_s;
  Eigen::MatrixXd x, y;           // T x 68 raw fits (pixels); the last fit held where none
  std::vector<uint8_t> found;     // 1 where the frame has a fit of its own
  Eigen::VectorXd residual;       // T: shape residual (box widths; 0 where not found)
  std::vector<uint8_t> detected;  // 1 where the detector placed this frame's box
  // 1 where the motion is not continuous with the frame before: the first fit, a fit after
  // frames without a face, a fit after a cut. Smoothing restarts there.
  std::vector<uint8_t> segment_start;
  int detector_runs = 0, roi_checks = 0, cuts = 0, degraded = 0;
  double fit_seconds = 0, detect_seconds = 0;  // CPU time of each part, fitting thread
  double fps = 0;

  int frames() const { return static_cast<int>(time_s.size()); }
};

// Fits every frame of `source` (from its start). Never throws for a frame without a face
// (found = 0); throws vox::Error when the source has no frames.
RawLandmarks FitLandmarks(FrameSource& source, const LandmarkModel& model,
                          const LandmarkTrackOptions& options);

}  // namespace vox::track
