// Raw PCM on a stream (standard input for the path "-"): interleaved signed 16-bit
// little-endian, the format of `sox ... -t raw -e signed -b 16 -` and `ffmpeg -f s16le -`, so
// audio can be piped in without a header. The rate cannot be sniffed, hence raw_rate.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "audio/frame_decoder.h"

namespace vox::audio {

// Reads from `stream` (not owned, not closed). Throws vox::Error naming `name` for a rate or
// channel count that is not positive. A trailing partial frame at the end of the stream is
// dropped: a pipe cut mid-sample carries no complete sample to return.
std::unique_ptr<FrameDecoder> OpenRawPcmDecoder(std::FILE* stream, const std::string& name,
                                                int rate, int channels);

}  // namespace vox::audio
