// The tracking options described once (core/option_table.h): what `voxface track` and `voxface
// train` offer as flags, what a trained model records of its tracker, and docs/options.md.
#pragma once

#include <vector>

#include "core/option_table.h"
#include "track/track_video.h"

namespace vox::track {

// In the order the CLI lists them; the provenance keys of the recorded ones are the names models
// have carried since each option appeared ("tracker", "track_passes", ...).
const std::vector<OptionField<TrackVideoOptions>>& TrackOptionFields();

}  // namespace vox::track
