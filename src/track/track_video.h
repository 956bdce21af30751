// One call from a video file to registered tracks, by any tracker backend (track/tracker.h):
// what `voxface track` and training call. The options carry every registered backend's own
// options struct (track/NAME/NAME_backend.h); `tracker` picks the one that runs.
#pragma once

#include <any>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/progress.h"
#include "track/tracks.h"

namespace vox::track {

[[noreturn]] void FailNoBackendOptions(const std::type_info& type);

struct TrackVideoOptions {
  // Every registered backend's options at their defaults (track/tracker_registry.h).
  TrackVideoOptions();

  // Backend (TrackerNames(): mesh, dlib, hybrid, import). dlib is the default: on GRID it reads
  // 95-104 % of a known 2-4 px lip parting (the mesh, lips on a*: 79-83 %; on grey: 26-36 %),
  // its lip opening follows speech best (r 0.708 over 100 clips; mesh 0.680) and it gives all 68
  // points (docs/landmarks.md, docs/tracking.md).
  std::string tracker = "dlib";

  // A backend's own options (MeshOptions, DlibOptions, HybridOptions, ImportBackendOptions, ...): a
  // backend may read another's (hybrid runs the mesh on the dlib fits).
  template <typename T>
  T& Get() {
    for (std::any& a : backends_)
      if (T* p = std::any_cast<T>(&a)) return *p;
    FailNoBackendOptions(typeid(T));
  }
  template <typename T>
  const T& Get() const {
    for (const std::any& a : backends_)
      if (const T* p = std::any_cast<T>(&a)) return *p;
    FailNoBackendOptions(typeid(T));
  }

  // Each backend's checks, then the tracker's name, then the checks on that choice; throws
  // vox::OptionError.
  void Validate() const;

 private:
  std::vector<std::any> backends_;  // in registration order
};

// Of the options given (by key), those that belong to a backend the chosen tracker neither is
// nor reads (`--lip-channel` with dlib), each as a sentence naming its flag and its tracker:
// they would be ignored, which the CLI refuses.
std::vector<std::string> IgnoredOptions(const TrackVideoOptions& options, const std::vector<std::string>& given);

// Tracks `path` with options.tracker. Errors name the video: OpenVideo's (missing, corrupt, no
// video stream), "no frames", no face found, a missing landmark model (install libdlib-data).
// `progress` hears the frames as they are tracked (Tracker::Track).
Tracks TrackVideo(const std::string& path, const TrackVideoOptions& options, const ProgressReporter& progress = {});

}  // namespace vox::track
