#include "track/track_option_fields.h"

#include <string>

#include "track/mesh/lip_channel.h"

namespace vox::track {
namespace {

using Field = OptionField<TrackVideoOptions>;

// Generic, so one accessor reads a const options struct and writes a mutable one.
#define VOX_FIELD(member) [](auto& o) -> auto& { return o.member; }

// A path field, kept in the table as text.
template <typename Ref>
Field PathField(std::string key, std::string flag, std::string help, Ref ref) {
  Field f;
  f.key = std::move(key);
  f.flag = std::move(flag);
  f.help = std::move(help);
  f.get = [ref](const TrackVideoOptions& o) { return nlohmann::json(std::string(ref(o))); };
  f.set = [ref](const nlohmann::json& j, TrackVideoOptions& o) { ref(o) = j.get<std::string>(); };
  f.recorded = false;  // a location on one machine, not a property of the model
  return f;
}

Field Unrecorded(Field f) {
  f.recorded = false;
  return f;
}

Field WithLegacy(Field f, nlohmann::json legacy) {
  f.legacy = std::move(legacy);
  return f;
}

std::vector<Field> MakeFields() {
  const TrackVideoOptions d;
  Field smooth = PlainField<TrackVideoOptions>(
      "track_smooth", "--no-smooth",
      "dlib: RTS-smooth the per-frame fits (off keeps the raw fits, ~0.2 px jitter; for comparisons)",
      VOX_FIELD(smooth));
  smooth.negated_flag = true;
  smooth.legacy = true;  // models from before the option were smoothed
  Field tracker = PlainField<TrackVideoOptions>(
      "tracker", "--tracker",
      "Face tracker: dlib (68 landmarks, RTS-smoothed; reads 95-104 % of a known 2-4 px lip parting), mesh "
      "(TR-98-20's spring mesh of SSD trackers, 26 points), hybrid (the mesh on the 68 points pulled toward "
      "dlib's fits)",
      VOX_FIELD(tracker));
  tracker.choices = {"dlib", "mesh", "hybrid"};
  tracker.legacy = "mesh";  // models from before the tracker choice were all tracked by the mesh
  return {
      tracker,
      PathField("landmark_model", "--landmark-model",
                "dlib 68-point shape predictor (Debian's libdlib-data installs it here)",
                VOX_FIELD(landmarks.model)),
      Unrecorded(PlainField<TrackVideoOptions>(
          "threads", "--threads",
          "dlib / hybrid: threads fitting 10-s chunks while one decodes (any count gives the same fits)",
          VOX_FIELD(follow.threads))),
      smooth,
      WithLegacy(PlainField<TrackVideoOptions>(
                     "landmark_subpixel", "",
                     "dlib: the predictor reads the frame this many times larger (16: known sub-pixel shifts "
                     "followed within 0.17 px RMS; 1x: 0.64)",
                     VOX_FIELD(landmarks.subpixel)),
                 d.landmarks.subpixel),
      WithLegacy(PlainField<TrackVideoOptions>(
                     "hybrid_prior_sd_iod", "--hybrid-prior-sd",
                     "hybrid: s.d. of a landmark fit's error in inter-ocular distances (0.01 = 0.6 px on GRID, "
                     "about the smoothed fits' error), i.e. its pull on the mesh",
                     VOX_FIELD(hybrid.prior_sd_iod)),
                 d.hybrid.prior_sd_iod),
      // Models from before the lip channel tracked the mesh's lips in grey.
      WithLegacy(NamedField<TrackVideoOptions>(
                     "track_lip_channel", "--lip-channel",
                     "mesh / hybrid: the channel the lip points track in; CIE a* separates lips from skin "
                     "(lip parting read 79-88 % vs 26-36 % in grey)",
                     VOX_FIELD(track.lip_channel), LipChannelName, ParseLipChannel, {"lab-a", "rg", "r", "gray"}),
                 "gray"),
      PlainField<TrackVideoOptions>("track_passes", "--passes",
                                    "mesh / hybrid: passes with spring re-estimation (\"a few\", TR-98-20 §2.1)",
                                    VOX_FIELD(track.passes)),
      PathField("cascades", "--cascades",
                "mesh: folder of OpenCV cascade XML files (empty: the opencv-data install)",
                VOX_FIELD(init.cascade_dir)),
      PathField("init_points", "--init",
                "mesh: points.json giving frame-0 pixel positions by name; missing names are fitted",
                VOX_FIELD(init_points)),
  };
}

#undef VOX_FIELD

}  // namespace

const std::vector<Field>& TrackOptionFields() {
  static const std::vector<Field> fields = MakeFields();
  return fields;
}

}  // namespace vox::track
