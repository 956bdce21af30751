// One call from a video file to registered tracks: open, initialise on frame 0 (cascades or the
// user's points), run the spring mesh for the configured passes. What `voxface track` calls.
#pragma once

#include <filesystem>
#include <string>

#include "track/face_init.h"
#include "track/mesh_tracker.h"
#include "track/tracks.h"

namespace vox::track {

struct TrackVideoOptions {
  TrackOptions track;
  InitOptions init;
  // points.json for frame 0 (name -> [x, y]); empty: automatic initialisation.
  std::filesystem::path init_points;
};

// Errors name the video: OpenVideo's (missing, corrupt, no video stream), "no frames", and the
// initialisation's (no face found: use --init).
Tracks TrackVideo(const std::string& path, const TrackVideoOptions& options);

// Where a run would start, without tracking: the frame (0 unless frame 0 has no face and a
// later one within InitOptions::search_frames does) and the points on it.
struct StartPoints {
  int frame = 0;
  std::vector<cv::Point2d> points;
};
StartPoints InitialPoints(const std::string& path, const TrackVideoOptions& options);

}  // namespace vox::track
