// From raw 68-point fits to Tracks: RTS smoothing (rts_smoother.h) unless disabled, per-point
// confidence from the agreement of each fit with the smoothed track, head registration on the
// skull-fixed points (ibug68::StableIndices). Shared by the dlib and hybrid backends.
#pragma once

#include "track/dlib/landmark_tracker.h"
#include "track/dlib/rts_smoother.h"
#include "track/tracks.h"

namespace vox::track {

// Median distance between the outer eye corners over the frames with a fit (the face size the
// smoother's noise levels scale with); 0 when no frame has one.
double MedianIod(const RawLandmarks& raw);

// Throws vox::Error naming `video` when no frame has a face. smooth = false keeps the raw fits
// (confidence 1 where found).
Tracks LandmarkTracks(const RawLandmarks& raw, const SmootherOptions& options, bool smooth,
                      const std::string& video);

}  // namespace vox::track
