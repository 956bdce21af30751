// The `import` backend's options (TrackVideoOptions::Get<ImportBackendOptions>()): a tracks file made
// earlier or by another tool (OpenFace 2.0 CSV, a points CSV or our tracks JSON,
// track/import/tracks_import.h), read in place of tracking the video. Training sets it per clip
// from the clip's tracks file.
#pragma once

#include <filesystem>

namespace vox::track {

struct ImportBackendOptions {  // not tracks_import.h's ImportOptions, the readers' own
  std::filesystem::path file;  // required when the import backend is chosen
};

}  // namespace vox::track
