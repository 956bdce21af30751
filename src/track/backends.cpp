// The tracker backends, registered in one explicit list (track/tracker_registry.h says why a
// list and not static registrars). The order is TrackerNames()'s and the unknown-tracker
// error's: mesh, dlib, hybrid, import. A new backend is a folder src/track/NAME/ whose
// tracker_NAME.cpp defines RegisterNAMETracker, and one line in each list below.
#include "track/tracker_registry.h"

namespace vox::track {

void RegisterMeshTracker(TrackerRegistry& registry);    // track/mesh/tracker_mesh.cpp
void RegisterDlibTracker(TrackerRegistry& registry);    // track/dlib/tracker_dlib.cpp
void RegisterHybridTracker(TrackerRegistry& registry);  // track/hybrid/tracker_hybrid.cpp
void RegisterImportTracker(TrackerRegistry& registry);  // track/import/tracker_import.cpp

void RegisterTrackerBackends(TrackerRegistry& registry) {
  RegisterMeshTracker(registry);
  RegisterDlibTracker(registry);
  RegisterHybridTracker(registry);
  RegisterImportTracker(registry);
}

}  // namespace vox::track
