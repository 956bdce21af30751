// The `mesh` backend: TR-98-20 §2.1's spring-coupled SSD mesh on the 26-point template,
// initialised on frame 0 by cascades (or the user's points), then the multi-pass relaxation.
// Its options (MeshOptions) and their table are here too.
#include "core/error.h"
#include "core/log.h"
#include "track/mesh/lip_channel.h"
#include "track/mesh/mesh_backend.h"
#include "track/track_option_fields.h"
#include "track/tracker_registry.h"

namespace vox::track {

namespace {

StartPoints Initialise(FrameSource& src, const MeshOptions& o) {
  src.Rewind();
  cv::Mat gray;
  double time = 0;
  if (!src.Next(&gray, &time)) Fail("{}: video has no frames", src.name());
  const FaceTemplate& face = DefaultFaceTemplate();
  if (!o.init_points.empty()) return {0, PointsFromJson(o.init_points, gray, face, o.init)};
  return WithContext(src.name() + ": initialising on frame 0", [&] {
    CheckCascades(o.init);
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
  explicit MeshBackend(MeshOptions o) : o_(std::move(o)) {}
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
  MeshOptions o_;
};

// Generic, so one accessor reads a const options struct and writes a mutable one.
#define VOX_FIELD(member) [](auto& o) -> auto& { return o.member; }

std::vector<OptionField<MeshOptions>> MeshFields() {
  return {
      // Models from before the lip channel tracked the mesh's lips in grey.
      WithLegacy(NamedField<MeshOptions>(
                     "track_lip_channel", "--lip-channel",
                     "mesh / hybrid: the channel the lip points track in; CIE a* separates lips from skin "
                     "(lip parting read 79-88 % vs 26-36 % in grey)",
                     VOX_FIELD(track.lip_channel), LipChannelName, ParseLipChannel, {"lab-a", "rg", "r", "gray"}),
                 "gray"),
      PlainField<MeshOptions>("track_passes", "--passes",
                              "mesh / hybrid: passes with spring re-estimation (\"a few\", TR-98-20 §2.1)",
                              VOX_FIELD(track.passes)),
      PathField<MeshOptions>("cascades", "--cascades",
                             "mesh: folder of OpenCV cascade XML files (empty: the opencv-data install)",
                             VOX_FIELD(init.cascade_dir)),
      PathField<MeshOptions>("init_points", "--init",
                             "mesh: points.json giving frame-0 pixel positions by name; missing names are fitted",
                             VOX_FIELD(init_points)),
  };
}

#undef VOX_FIELD

}  // namespace

StartPoints InitialPoints(const std::string& path, const TrackVideoOptions& o) {
  VideoFileSource src(path);
  return Initialise(src, o.Get<MeshOptions>());
}

void RegisterMeshTracker(TrackerRegistry& registry) {
  TrackerBackend b;
  b.name = "mesh";
  b.summary = "TR-98-20's spring mesh of SSD trackers, 26 points";
  b.options = MeshOptions{};
  b.fields = BackendFields(MeshFields());
  b.validate = [](const TrackVideoOptions& o) { o.Get<MeshOptions>().track.Validate(); };
  b.check_choice = [](const TrackVideoOptions& o) {
    if (!o.Get<MeshOptions>().init_points.empty() && o.tracker != "mesh")
      FailOption("--init points.json places the mesh tracker's template; the {} tracker finds the face itself",
           o.tracker);
  };
  b.make = [](const TrackVideoOptions& o) -> std::unique_ptr<Tracker> {
    o.Get<MeshOptions>().track.Validate();
    return std::make_unique<MeshBackend>(o.Get<MeshOptions>());
  };
  registry.Add(std::move(b));
}

}  // namespace vox::track
