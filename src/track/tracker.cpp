// Backend names and the factory.
#include "track/tracker.h"

#include "core/error.h"

namespace vox::track {

Tracks Tracker::Track(const std::string& video) const {
  VideoFileSource source(video);
  return Track(source);
}

const std::vector<std::string>& TrackerNames() {
  static const std::vector<std::string> names = {"mesh", "dlib", "hybrid", "import"};
  return names;
}

std::unique_ptr<Tracker> MakeTracker(const TrackVideoOptions& options) {
  options.Validate();
  if (options.tracker == "mesh") return MakeMeshTracker(options);
  if (options.tracker == "dlib") return MakeDlibTracker(options);
  if (options.tracker == "hybrid") return MakeHybridTracker(options);
  return MakeImportTracker(options);
}

}  // namespace vox::track
