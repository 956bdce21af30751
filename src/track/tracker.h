// The tracker backend seam: one interface from a video to Tracks, with the backends behind it,
// each in its own folder and registered by name (track/tracker_registry.h, track/backends.cpp):
//   mesh    TR-98-20 §2.1's spring-coupled mesh of SSD trackers on 26 template points
//   dlib    dlib's 68-point shape predictor, detection only when needed, RTS-smoothed
//   hybrid  the spring mesh on the 68 points, pulled toward the dlib fits
//   import  a tracks file from another tool (OpenFace 2.0 CSV, points CSV) for the video
// A backend is built once and may track many videos (training loads its models once). This
// header names no backend: callers pick one by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/progress.h"
#include "track/frame_source.h"
#include "track/tracks.h"

namespace vox::track {

struct TrackVideoOptions;  // track/track_video.h

class Tracker {
 public:
  virtual ~Tracker() = default;
  virtual const char* name() const = 0;
  // Tracks every frame of the video; errors name it. By default: Track(VideoFileSource(video)).
  virtual Tracks Track(const std::string& video) const;
  // The same, `progress` hearing "tracking" in frames as the tracker reads them (a pass of the
  // video each, "tracking, pass 2" for a backend that reads it again). By default the frames of
  // Track(VideoFileSource(video)) are counted; a backend without frames overrides it.
  virtual Tracks Track(const std::string& video, const ProgressReporter& progress) const;
  // Tracks every frame of `frames` (from its start; it may be rewound). The import backend has
  // no frames to track and throws vox::Error.
  virtual Tracks Track(FrameSource& frames) const = 0;
};

// The registered backends' names, in their registration order (the order above).
const std::vector<std::string>& TrackerNames();
// The backend registered as `options.tracker`, after options.Validate(): throws vox::Error
// listing the names when it is none of them.
std::unique_ptr<Tracker> MakeTracker(const TrackVideoOptions& options);

}  // namespace vox::track
