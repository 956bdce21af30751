// The `dlib` backend: FitLandmarks (detect rarely, follow the box) then LandmarkTracks (RTS).
// Its options (DlibOptions) and their table are here too.
#include "core/error.h"
#include "track/dlib/dlib_backend.h"
#include "track/dlib/landmark_tracks.h"
#include "track/track_option_fields.h"
#include "track/tracker_registry.h"

namespace vox::track {

namespace {

class DlibBackend : public Tracker {
 public:
  explicit DlibBackend(DlibOptions o) : o_(std::move(o)), model_(SharedLandmarkModel(o_.landmarks)) {}
  const char* name() const override { return "dlib"; }
  using Tracker::Track;
  Tracks Track(FrameSource& frames) const override {
    const RawLandmarks raw = FitLandmarks(frames, *model_, o_.follow);
    return LandmarkTracks(raw, o_.smoother, o_.smooth, frames.name());
  }

 private:
  DlibOptions o_;
  std::shared_ptr<const LandmarkModel> model_;
};

// Generic, so one accessor reads a const options struct and writes a mutable one.
#define VOX_FIELD(member) [](auto& o) -> auto& { return o.member; }

std::vector<OptionField<DlibOptions>> DlibFields() {
  const DlibOptions d;
  OptionField<DlibOptions> smooth = PlainField<DlibOptions>(
      "track_smooth", "--no-smooth",
      "dlib: RTS-smooth the per-frame fits (off keeps the raw fits, ~0.2 px jitter; for comparisons)",
      VOX_FIELD(smooth));
  smooth.negated_flag = true;
  smooth.legacy = true;  // models from before the option were smoothed
  return {
      PathField<DlibOptions>("landmark_model", "--landmark-model",
                             "dlib 68-point shape predictor (Debian's libdlib-data installs it here)",
                             VOX_FIELD(landmarks.model)),
      Unrecorded(PlainField<DlibOptions>(
          "threads", "--threads",
          "dlib / hybrid: threads fitting 10-s chunks while one decodes (any count gives the same fits)",
          VOX_FIELD(follow.threads))),
      smooth,
      WithLegacy(PlainField<DlibOptions>(
                     "landmark_subpixel", "",
                     "dlib: the predictor reads the frame this many times larger (16: known sub-pixel shifts "
                     "followed within 0.17 px RMS; 1x: 0.64)",
                     VOX_FIELD(landmarks.subpixel)),
                 d.landmarks.subpixel),
  };
}

#undef VOX_FIELD

}  // namespace

void RegisterDlibTracker(TrackerRegistry& registry) {
  TrackerBackend b;
  b.name = "dlib";
  b.summary = "68 landmarks, RTS-smoothed; reads 95-104 % of a known 2-4 px lip parting";
  b.options = DlibOptions{};
  b.fields = BackendFields(DlibFields());
  b.validate = [](const TrackVideoOptions& o) {
    const DlibOptions& d = o.Get<DlibOptions>();
    d.landmarks.Validate();
    d.follow.Validate();
    d.smoother.Validate();
  };
  b.make = [](const TrackVideoOptions& o) -> std::unique_ptr<Tracker> {
    return std::make_unique<DlibBackend>(o.Get<DlibOptions>());
  };
  registry.Add(std::move(b));
}

}  // namespace vox::track
