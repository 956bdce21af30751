// The `hybrid` backend: the spring mesh of SSD trackers on the 68 landmark points, relaxed with
// an extra data term pulling each node toward its (smoothed) dlib fit — SSD for sub-pixel
// frame-to-frame motion, the fits for no drift and the true lip contour. It runs the other two
// backends' pieces with their options (track/mesh/, track/dlib/); its own are HybridOptions.
#include <algorithm>

#include "core/error.h"
#include "core/log.h"
#include "track/dlib/dlib_backend.h"
#include "track/dlib/landmark_tracks.h"
#include "track/hybrid/hybrid_backend.h"
#include "track/ibug68.h"
#include "track/mesh/mesh_backend.h"
#include "track/track_option_fields.h"
#include "track/tracker_registry.h"

namespace vox::track {

void HybridOptions::Validate() const {
  if (!(prior_sd_iod > 0) || !(prior_sd_iod < 1)) FailOption("hybrid tracker: prior s.d. must be in (0, 1) IOD");
}

namespace {

class HybridBackend : public Tracker {
 public:
  explicit HybridBackend(const TrackVideoOptions& o)
      : hybrid_(o.Get<HybridOptions>()),
        dlib_(o.Get<DlibOptions>()),
        mesh_(o.Get<MeshOptions>().track),
        model_(SharedLandmarkModel(dlib_.landmarks)) {}
  const char* name() const override { return "hybrid"; }
  using Tracker::Track;
  Tracks Track(FrameSource& src) const override {
    const std::string& path = src.name();
    const RawLandmarks raw = FitLandmarks(src, *model_, dlib_.follow);
    const Tracks fits = LandmarkTracks(raw, dlib_.smoother, hybrid_.smoothed_prior, path);
    const int start = static_cast<int>(std::find(raw.found.begin(), raw.found.end(), 1) - raw.found.begin());
    std::vector<cv::Point2d> initial;
    for (int k = 0; k < fits.points(); ++k) initial.emplace_back(fits.x(start, k), fits.y(start, k));
    const double sd = hybrid_.prior_sd_iod * MedianIod(raw);
    PointPrior prior{fits.x, fits.y, fits.conf / (sd * sd)};
    for (int t = 0; t < raw.frames(); ++t)
      if (!raw.found[t]) prior.weight.row(t).setZero();
    Tracks tr = MeshTracker(ibug68::Template(), mesh_).Track(src, initial, start, &prior);
    // The mesh's NCC confidence drops whenever the mouth opens (the lip patches then show teeth
    // unlike their closed-mouth templates); the fits' agreement is the better confidence here.
    tr.conf = fits.conf;
    RegisterTracks(ibug68::StableIndices(), &tr);
    LogInfo("track: {}: hybrid mesh relaxed on {} landmark frames", path, raw.frames());
    return tr;
  }

 private:
  HybridOptions hybrid_;
  DlibOptions dlib_;
  TrackOptions mesh_;
  std::shared_ptr<const LandmarkModel> model_;
};

std::vector<OptionField<HybridOptions>> HybridFields() {
  const HybridOptions d;
  return {
      WithLegacy(PlainField<HybridOptions>(
                     "hybrid_prior_sd_iod", "--hybrid-prior-sd",
                     "hybrid: s.d. of a landmark fit's error in inter-ocular distances (0.01 = 0.6 px on GRID, "
                     "about the smoothed fits' error), i.e. its pull on the mesh",
                     [](auto& o) -> auto& { return o.prior_sd_iod; }),
                 d.prior_sd_iod),
  };
}

}  // namespace

void RegisterHybridTracker(TrackerRegistry& registry) {
  TrackerBackend b;
  b.name = "hybrid";
  b.summary = "the mesh on the 68 points pulled toward dlib's fits";
  b.options = HybridOptions{};
  b.fields = BackendFields(HybridFields());
  b.reads = {"mesh", "dlib"};  // the mesh runs on dlib's fits (HybridBackend)
  b.validate = [](const TrackVideoOptions& o) { o.Get<HybridOptions>().Validate(); };
  b.make = [](const TrackVideoOptions& o) -> std::unique_ptr<Tracker> {
    return std::make_unique<HybridBackend>(o);
  };
  registry.Add(std::move(b));
}

}  // namespace vox::track
