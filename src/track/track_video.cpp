// Video file -> tracks through the chosen backend; the mesh's initial points.
#include "track/track_video.h"

#include "core/error.h"
#include "track/tracker.h"

namespace vox::track {

void HybridOptions::Validate() const {
  if (!(prior_sd_iod > 0) || !(prior_sd_iod < 1)) Fail("hybrid tracker: prior s.d. must be in (0, 1) IOD");
}

void TrackVideoOptions::Validate() const {
  track.Validate();
  landmarks.Validate();
  follow.Validate();
  smoother.Validate();
  hybrid.Validate();
  const auto& names = TrackerNames();
  if (std::find(names.begin(), names.end(), tracker) == names.end())
    Fail("unknown tracker '{}' (use mesh, dlib, hybrid or import)", tracker);
  if (tracker == "import" && import_file.empty()) Fail("the import tracker needs a tracks file");
  if (!init_points.empty() && tracker != "mesh")
    Fail("--init points.json places the mesh tracker's template; the {} tracker finds the face itself", tracker);
}

Tracks TrackVideo(const std::string& path, const TrackVideoOptions& options) {
  return MakeTracker(options)->Track(path);
}

}  // namespace vox::track
