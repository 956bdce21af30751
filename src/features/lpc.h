// Linear prediction by autocorrelation + Levinson-Durbin (algorithms.md §5.3) and the LPC to
// cepstrum recursion shared with PLP (rastamat lpc2cep.m, algorithms.md §5.1 step 6).
// Convention: A(z) = 1 + sum_{i=1..p} a_i z^-i, a[0] = 1; the model spectrum is gain^2/|A|^2.
#pragma once

#include <vector>

namespace vox::features {

// Levinson-Durbin on autocorrelation r[0..order]: writes a[0..order] (a[0] = 1) and returns the
// prediction error E_p. `tmp` holds order+1 doubles. If r[0] <= 0 (digital silence) a = [1, 0..]
// and E_p = 0 are returned, so callers floor before taking logs.
double LevinsonDurbin(const double* r, int order, double* a, double* tmp);

// rastamat lpc2cep: c[0] = -log(a[0]), c[n] = -(a_n + (1/n) sum_{m=1}^{n-1} (n-m) a_m c_{n-m})
// after a <- a/a[0], for n = 1..num_cep-1; terms with n > order use a_n = 0 (standard
// recursion beyond the model order).
void LpcToCepstrum(const double* a, int order, int num_cep, double* c);

struct LpcOptions {
  // 12: four to five formant pole pairs below 8 kHz plus two poles for glottal source and lip
  // radiation, the usual order for 16 kHz speech; the CLI's --lpc-order changes it.
  int order = 12;
  // 0.97: the common first-order pre-emphasis that flattens the -6 dB/octave voiced tilt so
  // the poles fit formants rather than the source (algorithms.md §5.3).
  double preemphasis = 0.97;
  // 1e-9: white-noise correction r[0] *= 1 + 1e-9 (-90 dB) keeps Levinson stable on pure
  // tones and rounding without biasing real speech.
  double noise_correction = 1e-9;
  // Throws vox::Error on order < 1 or > 64, or preemphasis outside [0, 1).
  void Validate() const;
};

// Pre-emphasis (frame-local: the first sample keeps x[0](1 - alpha), as Kaldi does, so frames
// stay independent), Hamming window, biased autocorrelation, Levinson-Durbin.
class LpcComputer {
 public:
  struct Scratch {
    std::vector<double> frame, r, tmp;
  };
  LpcComputer(const LpcOptions& options, int frame_length);
  int order() const { return options_.order; }
  int frame_length() const { return static_cast<int>(window_.size()); }
  Scratch MakeScratch() const;
  // samples: frame_length(); a: order()+1 coefficients. Returns the prediction error
  // (gain^2, in squared full-scale units), 0 on digital silence.
  double Compute(const float* samples, double* a, Scratch* scratch) const;

 private:
  LpcOptions options_;
  std::vector<double> window_;
};

}  // namespace vox::features
