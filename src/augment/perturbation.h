// Training audio perturbations (issue 22 point 2): copies of each training clip's sound as other
// voices, microphones, channels and rooms would give it, the face track kept. The vocal HMM's
// output densities are then estimated from the clip and its copies alike, so they cover what
// users bring (TR-98-20 §2.2: the vocal HMM shares the facial HMM's states; only the audio
// side sees the copies).
//
// A recipe is a list of copies separated by ',', each a chain of steps joined by '+', applied in
// order to the clip's 16 kHz mono samples:
//   speed=F        speed perturbation with the tempo kept (Ko et al. 2015): resampled by F (pitch
//                  and formants x F, a shorter or longer vocal tract: Jaitly & Hinton's VTLP on
//                  the signal), then time-stretched back by FFmpeg's atempo; 0.8 <= F <= 1.25
//   band=LO-HI     a band-limited channel: 2-pole high-pass at LO and low-pass at HI Hz
//   rate=R         resampled to R Hz and back: nothing above R/2 (8000: a narrow-band recording)
//   noise=SNR      pink noise (FFmpeg's anoisesrc, seeded) at SNR dB below the clip's mean power
//   reverb=RT60    a room: an exponentially decaying noise impulse response, RT60 seconds, the
//                  level kept
//   mp3=KBPS / opus=KBPS   encoded and decoded again by LAME or libopus (libavcodec)
// "none" (or empty) is no copy. Example: "speed=0.9,speed=1.1,band=300-3400+noise=15".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vox::augment {

struct Step {
  enum class Kind { kSpeed, kBand, kRate, kNoise, kReverb, kMp3, kOpus };
  Kind kind;
  double a = 0, b = 0;  // speed F; band LO, HI; rate R; noise SNR; reverb RT60; codec kbit/s
};

using Copy = std::vector<Step>;

// Parses a recipe; throws vox::Error naming the step that is malformed or out of range.
std::vector<Copy> ParseRecipe(const std::string& recipe);
// The recipe's canonical text (as ParseRecipe reads it back; "none" for no copy).
std::string RecipeText(const std::vector<Copy>& copies);

// The copy of `samples` (mono, `rate` Hz) made by `copy`, the same length as the input, so row t
// of its features is still frame t of the video. `seed` fixes the noise and the room: the same
// samples, copy and seed give the same output.
std::vector<float> ApplyCopy(const Copy& copy, const std::vector<float>& samples, int rate, std::uint64_t seed);

}  // namespace vox::augment
