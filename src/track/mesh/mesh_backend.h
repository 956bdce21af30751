// The `mesh` backend's options (TrackVideoOptions::Get<MeshOptions>()): TR-98-20 §2.1's spring
// mesh of SSD trackers and its initialisation on frame 0. The hybrid backend runs the same mesh
// with `track` on the 68 landmark points.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "track/mesh/face_init.h"
#include "track/mesh/mesh_tracker.h"
#include "track/track_video.h"

namespace vox::track {

struct MeshOptions {
  // The spring mesh's settings (hybrid's mesh too) and its initialisation.
  TrackOptions track;
  InitOptions init;
  // points.json for frame 0 (name -> [x, y]); empty: automatic initialisation. mesh only.
  std::filesystem::path init_points;
};

// The mesh's start, without tracking: the frame (0 unless frame 0 has no face and a later one
// within InitOptions::search_frames does) and the template's points on it.
struct StartPoints {
  int frame = 0;
  std::vector<cv::Point2d> points;
};
StartPoints InitialPoints(const std::string& path, const TrackVideoOptions& options);

}  // namespace vox::track
