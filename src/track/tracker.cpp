// The registry of backends, and the factory that reads it.
#include "track/tracker.h"

#include "core/error.h"
#include "track/tracker_registry.h"

namespace vox::track {

Tracks Tracker::Track(const std::string& video) const {
  VideoFileSource source(video);
  return Track(source);
}

void TrackerRegistry::Add(TrackerBackend backend) {
  if (Find(backend.name) != nullptr) Fail("tracker backend '{}' registered twice", backend.name);
  backends_.push_back(std::move(backend));
}

const TrackerBackend* TrackerRegistry::Find(const std::string& name) const {
  for (const TrackerBackend& b : backends_)
    if (b.name == name) return &b;
  return nullptr;
}

const TrackerRegistry& TrackerBackends() {
  // Built on first use (a function-local static: safe from other objects' static constructors).
  static const TrackerRegistry registry = [] {
    TrackerRegistry r;
    RegisterTrackerBackends(r);
    return r;
  }();
  return registry;
}

const std::vector<std::string>& TrackerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const TrackerBackend& b : TrackerBackends().backends()) n.push_back(b.name);
    return n;
  }();
  return names;
}

std::unique_ptr<Tracker> MakeTracker(const TrackVideoOptions& options) {
  options.Validate();
  return TrackerBackends().Find(options.tracker)->make(options);
}

}  // namespace vox::track
