// The `dlib` backend's options (TrackVideoOptions::Get<DlibOptions>()): dlib's 68-point shape
// predictor, the detect-then-follow loop and the RTS smoother. The hybrid backend fits the same
// landmarks with them before its mesh relaxes on the fits.
#pragma once

#include "track/dlib/dlib_landmarks.h"
#include "track/dlib/landmark_tracker.h"
#include "track/dlib/rts_smoother.h"

namespace vox::track {

struct DlibOptions {
  // The landmark model, the detect-then-follow loop and the smoother (hybrid's fits too).
  LandmarkModelOptions landmarks;
  LandmarkTrackOptions follow;
  SmootherOptions smoother;
  // false: the raw per-frame fits, unsmoothed (for comparisons; jitter ~0.2 px).
  bool smooth = true;
};

}  // namespace vox::track
