// Tracker backends registered by name. Each backend (src/track/NAME/) describes itself once —
// its name, its own options struct with their defaults, its option table, its checks and its
// factory — and track/backends.cpp registers them all, in one explicit ordered list. An
// explicit list rather than static registrar objects: a static library's objects that nothing
// references are dropped by the linker, so a backend registered only by a static constructor
// would silently vanish from vox::track's users (the CLI, the tests); a call from backends.cpp
// references the backend, works the same for the static and the shared libraries, and fixes
// the order TrackerNames() and the errors list.
#pragma once

#include <any>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/option_table.h"
#include "track/track_video.h"
#include "track/tracker.h"

namespace vox::track {

struct TrackerBackend {
  std::string name;  // --tracker's value, a model's "tracker"
  // What --tracker's help says of it ("68 landmarks, ..."); empty: not a --tracker choice
  // (import: a tracks file comes with the clips, not from a flag).
  std::string summary;
  // The defaults of the backend's own options struct, which every TrackVideoOptions holds a copy
  // of (TrackVideoOptions::Get); empty: the backend has no options.
  std::any options;
  // Its option table, on TrackVideoOptions (BackendFields); track_option_fields.cpp joins them.
  std::vector<OptionField<TrackVideoOptions>> fields;
  // The other backends whose options it reads besides its own (hybrid: the mesh's and dlib's), so
  // that an option of a backend nobody chosen reads is refused instead of ignored.
  std::vector<std::string> reads;
  // Checks its own settings; run for every backend whichever is chosen, as they always were.
  std::function<void(const TrackVideoOptions&)> validate;
  // Checks against the choice of options.tracker (a file the chosen one needs, a setting only
  // it reads); the chosen backend's first, then the others'.
  std::function<void(const TrackVideoOptions&)> check_choice;
  // Builds it from validated options.
  std::function<std::unique_ptr<Tracker>(const TrackVideoOptions&)> make;
};

class TrackerRegistry {
 public:
  // Throws vox::Error on a name already registered.
  void Add(TrackerBackend backend);
  const std::vector<TrackerBackend>& backends() const { return backends_; }
  const TrackerBackend* Find(const std::string& name) const;

 private:
  std::vector<TrackerBackend> backends_;
};

// Every backend, registered on first use by RegisterTrackerBackends. Registering must not build a
// TrackVideoOptions (its constructor reads this registry).
const TrackerRegistry& TrackerBackends();
void RegisterTrackerBackends(TrackerRegistry& registry);  // track/backends.cpp

// A backend's option table (on its own options struct) as fields of TrackVideoOptions, which
// holds that struct.
template <typename Options>
std::vector<OptionField<TrackVideoOptions>> BackendFields(const std::vector<OptionField<Options>>& fields) {
  std::vector<OptionField<TrackVideoOptions>> out;
  for (const OptionField<Options>& f : fields)
    out.push_back(LiftField<TrackVideoOptions>(f, [](auto& o) -> auto& { return o.template Get<Options>(); }));
  return out;
}

}  // namespace vox::track
