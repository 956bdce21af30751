// Analysis framing and windows shared by every audio feature (algorithms.md §5.1 step 1).
//
// Framing follows rastamat's powspec.m / MATLAB specgram: analysis frame k covers samples
// [k*hop, k*hop + window) (src/core/glossary.h), and a signal of n samples has
// floor((n - (window - hop)) / hop) frames, i.e. only frames that fit entirely.
#pragma once

#include <cstdint>
#include <vector>

namespace vox::features {

struct FrameOptions {
  // 25 ms: rastamat's wintime, long enough for two pitch periods of most voices yet short
  // enough that the vocal tract is roughly stationary (Hermansky 1990).
  double window_s = 0.025;
  // 10 ms: rastamat's steptime, the speech-recognition standard 100 frames/s.
  double hop_s = 0.010;
  // Throws vox::Error unless 0 < hop_s <= window_s <= 1 s.
  void Validate() const;
};

// Sample-exact framing at one sample rate.
struct FrameLayout {
  int sample_rate = 0;
  int window = 0;  // samples, round(window_s * rate): 400 at 16 kHz, 200 at 8 kHz
  int hop = 0;     // samples, round(hop_s * rate): 160 at 16 kHz, 80 at 8 kHz

  static FrameLayout Make(const FrameOptions& options, int sample_rate);
  // rastamat's ncol: frames that fit entirely into `num_samples` (0 when too short).
  std::int64_t NumFrames(std::int64_t num_samples) const;
  // Centre of frame k in seconds; sample n is taken to span [n, n+1) / rate, so the centre of
  // [k*hop, k*hop + window) is (k*hop + window/2) / rate (12.5 ms for frame 0 at 16 kHz).
  double CentreTime(std::int64_t k) const;
  // First sample (may be negative) of a window of `length` samples centred like frame k.
  std::int64_t CentredStart(std::int64_t k, int length) const;
};

// MATLAB hanning(n): symmetric Hann without zero end points, 0.5(1 - cos(2 pi i/(n+1))),
// i = 1..n (rastamat powspec.m; algorithms.md §5.1).
std::vector<double> HanningWindow(int n);

// Octave hanning(n) / MATLAB hann(n): symmetric with zero end points,
// 0.5(1 - cos(2 pi i/(n-1))), i = 0..n-1 (what the rastamat fixtures were produced with).
std::vector<double> HannWindow(int n);

// Symmetric Hamming 0.54 - 0.46 cos(2 pi i/(n-1)), i = 0..n-1 (algorithms.md §5.3).
std::vector<double> HammingWindow(int n);

// Smallest power of two >= n (rastamat's NFFT = 2^ceil(log2(winpts))).
int NextPowerOfTwo(int n);

}  // namespace vox::features
