// The `dlib` backend: FitLandmarks (detect rarely, follow the box) then LandmarkTracks (RTS).
#include "core/error.h"
#include "track/dlib/landmark_tracks.h"
#include "track/tracker.h"

namespace vox::track {

namespace {

class DlibBackend : public Tracker {
 public:
  explicit DlibBackend(TrackVideoOptions o) : o_(std::move(o)), model_(SharedLandmarkModel(o_.landmarks)) {}
  const char* name() const override { return "dlib"; }
  using Tracker::Track;
  Tracks Track(FrameSource& frames) const override {
    const RawLandmarks raw = FitLandmarks(frames, *model_, o_.follow);
    return LandmarkTracks(raw, o_.smoother, o_.smooth, frames.name());
  }

 private:
  TrackVideoOptions o_;
  std::shared_ptr<const LandmarkModel> model_;
};

}  // namespace

std::unique_ptr<Tracker> MakeDlibTracker(const TrackVideoOptions& options) {
  return std::make_unique<DlibBackend>(options);
}

}  // namespace vox::track
