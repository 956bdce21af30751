// Shared by the audio targets: an opened source is read to the end, as `voxface animate` and
// `voxface features` read it, and every sample must be finite and within full scale (the
// AudioSource contract, audio/audio_source.h). Reading stops after 60 s of output: a few KB at a
// header's 1 Hz is half an hour of 16 kHz samples, whose time is the stream's length, not a bug,
// and past the first blocks the decode loop only repeats itself.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "audio/audio_source.h"

namespace vox::fuzz {

inline void ReadToTheEnd(audio::AudioSource& source) {
  std::vector<float> block(4096);
  std::size_t total = 0;
  while (const std::size_t n = source.Read(block.data(), block.size())) {
    total += n;
    for (std::size_t i = 0; i < n; ++i)
      if (!(std::abs(block[i]) <= 1.0f)) {
        std::fprintf(stderr, "fuzz: %s: sample %g is outside [-1, 1]\n", source.name().c_str(),
                     static_cast<double>(block[i]));
        std::abort();
      }
    if (total >= 60u * static_cast<std::size_t>(source.sample_rate())) return;
  }
}

}  // namespace vox::fuzz
