// Fundamental frequency and voicing from the normalised square difference function (NSDF) of
// McLeod & Wyvill's MPM ("A smarter way to find pitch", ICMC 2005), a normalised
// autocorrelation closely related to YIN: n(tau) = 2 r(tau) / m(tau) with
// r(tau) = sum_j x_j x_{j+tau} and m(tau) = sum_j (x_j^2 + x_{j+tau}^2) over the overlap, so
// n lies in [-1, 1] and equals 1 for a perfectly periodic signal at its period. The first key
// maximum within `peak_ratio` of the highest one is the period (avoids octave errors), refined
// by parabolic interpolation; its height is the voicing probability.
#pragma once

#include <complex>
#include <vector>

#include <unsupported/Eigen/FFT>

namespace vox::features {

struct PitchOptions {
  // 40 ms: two periods of a 50 Hz voice, so the lowest f0 still has a full overlap window.
  double window_s = 0.040;
  // 60 Hz: below the lowest modal male voices (creak excluded).
  double min_hz = 60.0;
  // 500 Hz: above women's and children's speaking f0; higher peaks would be formant ripple.
  double max_hz = 500.0;
  // 0.9: MPM's k; a key maximum at 90 % of the best one wins, picking the fundamental rather
  // than a multiple of the period.
  double peak_ratio = 0.9;
  // 0.45: NSDF peak below which the frame is unvoiced (f0_hz 0); noise peaks stay near 0.2.
  double voicing_threshold = 0.45;
  // -60 dBFS RMS: frames quieter than this are silence (voicing 0), whatever their NSDF.
  double silence_dbfs = -60.0;
  void Validate() const;
};

class PitchComputer {
 public:
  struct Scratch {
    Eigen::FFT<double> fft;
    std::vector<double> frame, acf;
    std::vector<std::complex<double>> spectrum;
  };

  PitchComputer(const PitchOptions& options, int sample_rate);
  // Samples per pitch frame (centred on the analysis frame's centre by the caller).
  int window() const { return window_; }
  Scratch MakeScratch() const;
  // samples: window() values. Writes f0 in Hz (0 when unvoiced) and voicing in [0, 1].
  void Compute(const float* samples, double* f0_hz, double* voicing, Scratch* scratch) const;

 private:
  PitchOptions options_;
  int sample_rate_, window_, nfft_, min_lag_, max_lag_;
};

}  // namespace vox::features
