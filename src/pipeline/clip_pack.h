// A loaded clip as bytes (core/pack.h), for the ranks of a training job to exchange (LoadClips
// tracks each rank's share and gathers the rest) and for a checkpoint to keep the loaded clips,
// so a resumed job does not track them again. Every field round-trips bit for bit.
#pragma once

#include <string>
#include <string_view>

#include "pipeline/clip_data.h"

namespace vox::pipeline {

std::string PackClip(const ClipData& clip);
// Throws vox::Error naming `what` when the bytes are not a packed clip.
ClipData UnpackClip(std::string_view bytes, const std::string& what);

}  // namespace vox::pipeline
