// Samples already in memory (a game engine's buffer, a numpy array) as an AudioSource: the same
// downmix, resampling and finiteness checks as a decoded file (decode_pipeline.h).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "audio/audio_source.h"

namespace vox::audio {

// `count` floats, `channels` interleaved, at `rate` Hz, full scale 1.0; not copied, so they must
// outlive the source. Throws vox::Error naming `name` for a rate outside 1 Hz..10 MHz, a channel
// count outside 1..256, or a count that is not a whole number of frames.
std::unique_ptr<AudioSource> OpenSamples(const float* samples, std::size_t count, int rate, int channels,
                                         const std::string& name, const OpenAudioOptions& options);

}  // namespace vox::audio
