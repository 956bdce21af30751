#include "audio/downmix.h"

#include <algorithm>

#include "core/error.h"

namespace vox::audio {

void DownmixToMono(const float* interleaved, std::size_t frames, int channels, float* out) {
  VOX_ASSERT(channels >= 1);
  if (channels == 1) {
    if (out != interleaved) std::copy(interleaved, interleaved + frames, out);
    return;
  }
  // Accumulate in double: with six channels near full scale, float rounding would otherwise
  // make a pure-DC input come back a few ulps off (the "DC offset unchanged" property).
  const double scale = 1.0 / channels;
  for (std::size_t i = 0; i < frames; ++i) {
    const float* frame = interleaved + i * static_cast<std::size_t>(channels);
    double sum = 0.0;
    for (int c = 0; c < channels; ++c) sum += frame[c];
    out[i] = static_cast<float>(sum * scale);
  }
}

}  // namespace vox::audio
