// Video file -> tracks through the chosen backend; the options every backend keeps.
#include "track/track_video.h"

#include "core/error.h"
#include "track/tracker_registry.h"

namespace vox::track {

void FailNoBackendOptions(const std::type_info& type) {
  Fail("tracker options: no registered backend keeps options of type {}", type.name());
}

TrackVideoOptions::TrackVideoOptions() {
  for (const TrackerBackend& b : TrackerBackends().backends())
    if (b.options.has_value()) backends_.push_back(b.options);
}

void TrackVideoOptions::Validate() const {
  const TrackerRegistry& registry = TrackerBackends();
  for (const TrackerBackend& b : registry.backends())
    if (b.validate) b.validate(*this);
  const TrackerBackend* chosen = registry.Find(tracker);
  if (chosen == nullptr) {
    // "mesh, dlib, hybrid or import": the registered names, in their order.
    const auto& names = TrackerNames();
    std::string list;
    for (size_t i = 0; i < names.size(); ++i)
      list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    Fail("unknown tracker '{}' (use {})", tracker, list);
  }
  if (chosen->check_choice) chosen->check_choice(*this);
  for (const TrackerBackend& b : registry.backends())
    if (&b != chosen && b.check_choice) b.check_choice(*this);
}

Tracks TrackVideo(const std::string& path, const TrackVideoOptions& options, const ProgressReporter& progress) {
  return MakeTracker(options)->Track(path, progress);
}

}  // namespace vox::track
