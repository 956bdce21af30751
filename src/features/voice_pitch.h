// A voice's typical pitch: the median f0 of its voiced analysis frames (MPM, pitch.h). The
// training speaker's is stored in the model; VTLN at animate time compares the input's with it
// (runtime/warp.h).
#pragma once

#include <vector>

#include "audio/audio_source.h"

namespace vox::features {

// f0 (Hz) of every voiced 10 ms analysis frame of `source`, read to its end.
std::vector<double> VoicedF0(audio::AudioSource& source);

// The median of `f0` (0 when empty).
double MedianF0(std::vector<double> f0);

}  // namespace vox::features
