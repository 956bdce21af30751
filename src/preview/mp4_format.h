// The MP4 previews (2D photo warp or 3D head, the input's audio muxed in) as the export stage's
// format "mp4", for libvoxface_train to register (export/registry.h RegisterFormat).
#pragma once

#include <memory>

#include "export/format.h"

namespace vox::preview {

std::shared_ptr<const exporting::Format> MakeMp4Format();

}  // namespace vox::preview
