// One frame of a video as an image file's bytes: the model's reference face (its PNG section),
// from the first training clip.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vox::video {

// Frame `frame` (0-based, decode order) of `path` as PNG bytes. Throws vox::Error naming the
// video when it is shorter or cannot be decoded.
std::vector<uint8_t> EncodeFramePng(const std::string& path, int frame);

}  // namespace vox::video
