// Short-time power spectrum as rastamat powspec.m (algorithms.md §5.1 step 1): Hann window,
// signal scaled to 16-bit units, zero-padded FFT of NFFT = next power of two, |X|^2 plus the
// constant `window` "dither" floor in every bin, and log energy e = log(sum of the bins).
// The FFT is <unsupported/Eigen/FFT> on its FFTW backend (EIGEN_FFTW_DEFAULT, src/CMakeLists.txt).
//
// Two conventions, because MATLAB and GNU Octave disagree in the two functions powspec.m calls:
//  * kOctave (default; what the shared/fixtures/rastaplp reference was produced with): Octave's
//    hanning(N) = 0.5 - 0.5 cos(2 pi n/(N-1)), n = 0..N-1 (zero end points), and Octave's
//    specgram() returns bins 0..NFFT/2-1 only (no Nyquist bin), so audspec.m, which infers
//    nfft = 2 (rows - 1), lays the Bark filters out for an FFT of NFFT-2 points.
//  * kMatlab: MATLAB hanning (no zero end points) and specgram rows 0..NFFT/2 — the
//    definitions algorithms.md §5.1 and verify/rastaplp.py transliterate.
// The two differ by ~1e-2 in the cepstra; the fixtures decide the default.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "features/frame_analysis.h"

namespace vox::features {

enum class SpectrumConvention { kOctave, kMatlab };

struct PowerSpectrumOptions {
  // kOctave: reproduces the rastamat reference fixtures (Octave 7.3 run) to 1e-9.
  SpectrumConvention convention = SpectrumConvention::kOctave;
  // rastamat multiplies [-1, 1] samples by 32768 so the dither floor is one 16-bit step.
  double scale = 32768.0;
  // rastamat's dither=1: adds `window` to every bin, the expected spectrum of a one-step white
  // dither, instead of random noise; keeps every log finite on digital silence.
  bool dither = true;
};

class PowerSpectrumComputer {
 public:
  // Caller-owned scratch: the FFT plan and buffers, sized once by MakeScratch().
  struct Scratch {
    Eigen::FFT<double> fft;
    std::vector<double> frame;
    std::vector<std::complex<double>> spectrum;
  };

  PowerSpectrumComputer(const FrameLayout& layout, const PowerSpectrumOptions& options);

  int nfft() const { return nfft_; }
  // Rows of the spectrum: NFFT/2 (kOctave) or NFFT/2 + 1 (kMatlab).
  int num_bins() const { return num_bins_; }
  const FrameLayout& layout() const { return layout_; }
  Scratch MakeScratch() const;

  // samples: layout().window samples; power: num_bins() values. Returns the bins' sum, the
  // power whose LogEnergy() is rastamat's log energy (kept apart so it can be noise-suppressed).
  double Compute(const float* samples, double* power, Scratch* scratch) const;
  // powspec.m (2012-09-03): e = log(sum(y)) after the dither; floored so silence without
  // dither still gives a finite value.
  static double LogEnergy(double total) { return std::log(std::max(total, 1e-10)); }

 private:
  FrameLayout layout_;
  PowerSpectrumOptions options_;
  int nfft_, num_bins_;
  std::vector<double> window_;  // Hann times scale
};

}  // namespace vox::features
