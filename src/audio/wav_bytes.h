// A file's sound as the bytes of a 16-bit PCM WAV at the file's own rate and channel count, for
// carrying the input's audio where its container cannot go (a browser page plays WAV, not an
// MPEG-1 video's MP2 track).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vox::audio {

// Throws vox::Error naming `path` when it cannot be decoded, or when the result would pass
// 4 GiB (the WAV size field's limit).
std::vector<std::uint8_t> NativeWavBytes(const std::string& path);

}  // namespace vox::audio
