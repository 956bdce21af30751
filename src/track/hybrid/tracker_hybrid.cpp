// The `hybrid` backend: the spring mesh of SSD trackers on the 68 landmark points, relaxed with
// an extra data term pulling each node toward its (smoothed) dlib fit — SSD for sub-pixel
// frame-to-frame motion, the fits for no drift and the true lip contour.
#include <algorithm>

#include "core/error.h"
#include "core/log.h"
#include "track/ibug68.h"
#include "track/dlib/landmark_tracks.h"
#include "track/tracker.h"

namespace vox::track {

namespace {

class HybridBackend : public Tracker {
 public:
  explicit HybridBackend(TrackVideoOptions o) : o_(std::move(o)), model_(SharedLandmarkModel(o_.landmarks)) {}
  const char* name() const override { return "hybrid"; }
  using Tracker::Track;
  Tracks Track(FrameSource& src) const override {
    const std::string& path = src.name();
    const RawLandmarks raw = FitLandmarks(src, *model_, o_.follow);
    const Tracks fits = LandmarkTracks(raw, o_.smoother, o_.hybrid.smoothed_prior, path);
    const int start = static_cast<int>(std::find(raw.found.begin(), raw.found.end(), 1) - raw.found.begin());
    std::vector<cv::Point2d> initial;
    for (int k = 0; k < fits.points(); ++k) initial.emplace_back(fits.x(start, k), fits.y(start, k));
    const double sd = o_.hybrid.prior_sd_iod * MedianIod(raw);
    PointPrior prior{fits.x, fits.y, fits.conf / (sd * sd)};
    for (int t = 0; t < raw.frames(); ++t)
      if (!raw.found[t]) prior.weight.row(t).setZero();
    Tracks tr = MeshTracker(ibug68::Template(), o_.track).Track(src, initial, start, &prior);
    // The mesh's NCC confidence drops whenever the mouth opens (the lip patches then show teeth
    // unlike their closed-mouth templates); the fits' agreement is the better confidence here.
    tr.conf = fits.conf;
    RegisterTracks(ibug68::StableIndices(), &tr);
    LogInfo("track: {}: hybrid mesh relaxed on {} landmark frames", path, raw.frames());
    return tr;
  }

 private:
  TrackVideoOptions o_;
  std::shared_ptr<const LandmarkModel> model_;
};

}  // namespace

std::unique_ptr<Tracker> MakeHybridTracker(const TrackVideoOptions& options) {
  return std::make_unique<HybridBackend>(options);
}

}  // namespace vox::track
