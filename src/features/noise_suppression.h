// Additive-noise suppression of band powers, causal so it streams (issue 22: noise makes the
// mouth move in the silences, where the noise's energy reads as speech).
//
// Per channel (a Bark band of the PLP chain, or the frame's total power for the energy column):
//  1. the noise power is tracked by minimum statistics (Martin 2001): the power is smoothed over
//     frames by a one-pole filter, and the noise estimate is the smallest smoothed value within
//     the last `window_s` seconds. Speech has pauses within any 1-2 s, so the minimum rests on
//     noise; it follows a changing noise level with a lag of at most one window. The window is
//     kept as U = 8 sub-windows of V frames (Martin's U x V scheme), so each frame costs O(U)
//     and nothing is allocated per frame.
//  2. power spectral subtraction with a floor (Berouti, Schwartz & Makhoul 1979):
//       P' = max(P - alpha N, beta N)
//     alpha > 1 makes up for the minimum's bias below the noise's mean (Martin: about 1.5-2
//     for these window lengths) and removes the noise's upper fluctuations; the floor beta N
//     keeps every value positive and gives noise-only frames the same level relative to the
//     noise, whatever its level, which the per-utterance normalisation then removes.
// On clean speech N sits near the dither floor, far below the speech, and P' ~ P. Before an
// input's first pause the estimate is its quietest frame so far: speech from the very first
// frame is taken down until the first dip between syllables (typically 0.1-0.3 s); a causal
// estimate cannot know better without looking ahead. A sound as steady as noise (a held
// tone, a hum) is taken for noise: it falls to the floor, as a hum should.
// Index conventions: channel c = 0..channels-1; frame n counts from the utterance's start.
#pragma once

#include <cstdint>
#include <vector>

namespace vox::features {

struct NoiseSuppressionOptions {
  // Off by default, so models trained without it compute the features they were trained on.
  bool enabled = false;
  // 1.5 s: Martin 2001's window (D = 96-150 frames): long enough to span a pause between
  // words, short enough to follow a noise whose level drifts.
  double window_s = 1.5;
  // 0.7: one-pole smoothing of each channel's power before the minimum, as Martin's
  // fixed-smoothing variant; the minimum of unsmoothed band powers reads far below the mean.
  double smoothing = 0.7;
  // 1.5: Martin 2001's bias compensation for a minimum over this window (the smoothed
  // minimum reads about 1/1.5 of the noise's mean), so the mean noise is what is subtracted.
  // Oversubtracting (Berouti's alpha 2-3) took more of the weak consonants with the noise:
  // on the 80/20 split 10 dB noise read 0.758 / 0.750 / 0.736 with 1.5 / 2 / 3.
  double subtraction = 1.5;
  // 0.1 (-10 dB): Berouti's spectral floor beta, relative to the noise estimate; lower floors
  // leave isolated residues ("musical noise") that the log of the PLP chain magnifies.
  double floor = 0.1;
  void Validate() const;
};

class NoiseSuppressor {
 public:
  static constexpr int kSubWindows = 8;  // Martin's U

  // Per utterance: the smoothed power and the sub-window minima of every channel.
  struct State {
    std::vector<double> smoothed, current_min;
    std::vector<double> sub_minima;  // channels x kSubWindows, +inf until filled
    std::int64_t frames = 0;
  };

  // hop_s: the analysis frames' spacing, which turns window_s into frames.
  NoiseSuppressor(const NoiseSuppressionOptions& options, int channels, double hop_s);
  int window_frames() const { return kSubWindows * sub_window_; }
  State MakeState() const;
  // power[c] <- max(power[c] - alpha N_c, beta N_c) with N_c estimated from frames <= this one.
  void Apply(double* power, State* state) const;

 private:
  NoiseSuppressionOptions options_;
  int channels_, sub_window_;
};

}  // namespace vox::features
