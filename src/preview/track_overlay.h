// The tracks drawn over their video (`voxface track --overlay`): each frame's mesh with the
// points coloured by confidence, the input's sound muxed back in, so a track can be checked by
// eye and ear.
#pragma once

#include <string>

#include "core/progress.h"
#include "track/tracks.h"

namespace vox::preview {

// Writes `out` (MP4, H.264) from `video` re-decoded; frames beyond the tracks are dropped.
// `progress` hears "writing NAME" in frames, of the tracks' count.
void WriteTrackOverlay(const std::string& video, const track::Tracks& tracks, const std::string& out,
                       const ProgressReporter& progress = {});

}  // namespace vox::preview
