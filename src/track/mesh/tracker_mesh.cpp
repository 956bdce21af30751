// The `mesh` backend: TR-98-20 §2.1's spring-coupled SSD mesh on the 26-point template,
// initialised on frame 0 by cascades (or the user's points), then the multi-pass relaxation.
#include "core/error.h"
#include "core/log.h"
#include "track/tracker.h"

namespace vox::track {

namespace {

StartPoints Initialise(FrameSource& src, const TrackVideoOptions& o) {
  src.Rewind();
  cv::Mat gray;
  double time = 0;
  if (!src.Next(&gray, &time)) Fail("{}: video has no frames", src.name());
  const FaceTemplate& face = DefaultFaceTemplate();
  if (!o.init_points.empty()) return {0, PointsFromJson(o.init_points, gray, face, o.init)};
  return WithContext(src.name() + ": initialising on frame 0", [&] {
    for (int t = 0;; ++t) {
      try {
        return StartPoints{t, DetectFacePoints(gray, face, o.init)};
      } catch (const Error&) {
        // Frame 0 decides the message; later frames are only a second chance.
        if (t + 1 >= o.init.search_frames || !src.Next(&gray, &time)) {
          if (t == 0) throw;
          Fail("no face found in frames 0-{}; give the points with --init points.json", t);
        }
      }
    }
  });
}

class MeshBackend : public Tracker {
 public:
  explicit MeshBackend(TrackVideoOptions o) : o_(std::move(o)) {}
  const char* name() const override { return "mesh"; }
  using Tracker::Track;
  Tracks Track(FrameSource& src) const override {
    const std::string& path = src.name();
    const StartPoints init = Initialise(src, o_);
    if (init.frame > 0)
      LogInfo("track: {}: no face on frames 0-{}, starting at frame {}", path, init.frame - 1, init.frame);
    const MeshTracker tracker(DefaultFaceTemplate(), o_.track);
    Tracks tr = tracker.Track(src, init.points, init.frame);
    LogInfo("track: {}: {} frames, {} points, mean confidence {:.2f}", path, tr.frames(), tr.points(),
            tr.conf.mean());
    return tr;
  }

 private:
  TrackVideoOptions o_;
};

}  // namespace

StartPoints InitialPoints(const std::string& path, const TrackVideoOptions& o) {
  VideoFileSource src(path);
  return Initialise(src, o);
}

std::unique_ptr<Tracker> MakeMeshTracker(const TrackVideoOptions& options) {
  options.track.Validate();
  return std::make_unique<MeshBackend>(options);
}

}  // namespace vox::track
