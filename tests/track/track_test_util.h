// Helpers shared by the track tests: errors against ground truth, a GRID clip finder.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "track/track_video.h"
#include "track/tracks.h"

namespace vox::track::testing {

struct PointErrors {
  double mean = 0;
  double max = 0;
};

// Euclidean error of tracked points against truth over frames [first, last) and the given
// points (all points when `which` is empty).
PointErrors Errors(const Tracks& tracks, const std::vector<std::vector<cv::Point2d>>& truth,
                   const std::vector<int>& which = {}, int first = 0, int last = -1);

// The tracker options' defaults, as one object (a temporary TrackVideoOptions{} in a call trips
// GCC 12's -Wmaybe-uninitialized on its strings).
const TrackVideoOptions& DefaultOptions();

// Path of a GRID s1 clip under VOX_SHARED_DIR, or "" when ../shared is absent.
std::string GridClip(const std::string& stem);
std::vector<std::string> GridClips();

}  // namespace vox::track::testing
