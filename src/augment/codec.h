// A lossy codec round trip in memory (libavcodec): what a recording sounds like after MP3 or
// Opus at a low bit rate, for the training perturbations (perturbation.h).
#pragma once

#include <string>
#include <vector>

namespace vox::augment {

// `samples` (mono, `rate` Hz) encoded by FFmpeg's encoder `encoder` ("libmp3lame", "libopus") at
// `bitrate` bit/s and decoded again, aligned to the input (the codec's delay removed) and of the
// same length. Throws vox::Error when FFmpeg lacks the encoder or it refuses the settings.
std::vector<float> CodecRoundTrip(const std::vector<float>& samples, int rate, const std::string& encoder,
                                  int bitrate);

}  // namespace vox::augment
