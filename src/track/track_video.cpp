// Video file -> tracks: initialisation on frame 0, then the multi-pass spring mesh.
#include "track/track_video.h"

#include "core/error.h"
#include "core/log.h"

namespace vox::track {

namespace {

std::vector<cv::Point2d> Initialise(VideoFileSource& src, const TrackVideoOptions& o) {
  cv::Mat gray;
  double time = 0;
  if (!src.Next(&gray, &time)) Fail("{}: video has no frames", src.name());
  const FaceTemplate& face = DefaultFaceTemplate();
  if (!o.init_points.empty()) return PointsFromJson(o.init_points, gray, face, o.init);
  return WithContext(src.name() + ": initialising on frame 0", [&] {
    return DetectFacePoints(gray, face, o.init);
  });
}

}  // namespace

std::vector<cv::Point2d> InitialPoints(const std::string& path, const TrackVideoOptions& o) {
  VideoFileSource src(path);
  return Initialise(src, o);
}

Tracks TrackVideo(const std::string& path, const TrackVideoOptions& o) {
  o.track.Validate();
  VideoFileSource src(path);
  const std::vector<cv::Point2d> init = Initialise(src, o);
  const MeshTracker tracker(DefaultFaceTemplate(), o.track);
  Tracks tr = tracker.Track(src, init);
  LogInfo("track: {}: {} frames, {} points, mean confidence {:.2f}", path, tr.frames(), tr.points(),
          tr.conf.mean());
  return tr;
}

}  // namespace vox::track
