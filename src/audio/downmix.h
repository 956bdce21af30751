// Channel downmix for the audio front end: the features (TR-98-20 §3) are computed on one
// channel, and averaging keeps a centred voice at its level whatever the channel count.
#pragma once

#include <cstddef>

namespace vox::audio {

// out[i] = mean over c of interleaved[i * channels + c], for i < frames. `out` may alias
// `interleaved` (the write index never passes the read index). Mono input is copied as is.
void DownmixToMono(const float* interleaved, std::size_t frames, int channels, float* out);

}  // namespace vox::audio
