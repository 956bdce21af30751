// The tracker flags `track`, `train` share: which backend, and its main settings.
#pragma once

#include <CLI/CLI.hpp>

#include "track/track_video.h"

namespace vox::cli {

// --tracker, --landmark-model, --threads, --no-smooth, --hybrid-prior-sd, --lip-channel, --passes,
// --cascades, writing into `o`.
void AddTrackerFlags(CLI::App* app, track::TrackVideoOptions* o);

}  // namespace vox::cli
