// Video file -> tracks through the chosen backend; the options every backend keeps.
#include "track/track_video.h"

#include <algorithm>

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
    FailOption("unknown tracker '{}' (use {})", tracker, list);
  }
  if (chosen->check_choice) chosen->check_choice(*this);
  for (const TrackerBackend& b : registry.backends())
    if (&b != chosen && b.check_choice) b.check_choice(*this);
}

std::vector<std::string> IgnoredOptions(const TrackVideoOptions& options, const std::vector<std::string>& given) {
  std::vector<std::string> ignored;
  const TrackerRegistry& registry = TrackerBackends();
  const TrackerBackend* chosen = registry.Find(options.tracker);
  if (chosen == nullptr) return ignored;  // Validate names the unknown tracker
  for (const std::string& key : given)
    for (const TrackerBackend& owner : registry.backends()) {
      const auto* field = FindOptionField(owner.fields, key);
      if (field == nullptr || owner.name == chosen->name) continue;
      if (std::find(chosen->reads.begin(), chosen->reads.end(), owner.name) != chosen->reads.end()) continue;
      const std::string name = field->flag.empty() ? "'" + key + "'" : field->flag;
      ignored.push_back(fmt::format("{} is an option of the {} tracker, which --tracker {} does not run (give "
                                    "--tracker {})",
                                    name, owner.name, options.tracker, owner.name));
    }
  return ignored;
}

Tracks TrackVideo(const std::string& path, const TrackVideoOptions& options, const ProgressReporter& progress) {
  return MakeTracker(options)->Track(path, progress);
}

}  // namespace vox::track
