// kissfft multiplies std::complex<double>; without this GCC guards every product with the
// C99 Annex G NaN/Inf recovery (a libcall): energy-only extraction of the GRID audio took 137
// instead of 100 ms. The inputs are finite, so the recovery can never trigger.
#pragma GCC optimize("cx-limited-range")

#include "features/power_spectrum.h"


#include "core/fft_planning.h"

namespace vox::features {

PowerSpectrumComputer::PowerSpectrumComputer(const FrameLayout& layout,
                                             const PowerSpectrumOptions& options)
    : layout_(layout), options_(options), nfft_(NextPowerOfTwo(layout.window)) {
  const bool octave = options_.convention == SpectrumConvention::kOctave;
  num_bins_ = octave ? nfft_ / 2 : nfft_ / 2 + 1;
  window_ = octave ? HannWindow(layout.window) : HanningWindow(layout.window);
  for (double& w : window_) w *= options_.scale;
}

PowerSpectrumComputer::Scratch PowerSpectrumComputer::MakeScratch() const {
  Scratch s;
  s.fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  s.frame.assign(nfft_, 0.0);
  s.spectrum.assign(nfft_ / 2 + 1, {});
  // Warm the plan cache so Compute() never allocates (nor plans, which is not thread-safe).
  const std::lock_guard<std::mutex> lock(FftPlanningMutex());
  s.fft.fwd(s.spectrum.data(), s.frame.data(), nfft_);
  return s;
}

double PowerSpectrumComputer::Compute(const float* samples, double* power,
                                      Scratch* scratch) const {
  double* frame = scratch->frame.data();
  for (int i = 0; i < layout_.window; ++i) frame[i] = window_[i] * samples[i];
  for (int i = layout_.window; i < nfft_; ++i) frame[i] = 0.0;
  scratch->fft.fwd(scratch->spectrum.data(), frame, nfft_);
  const double floor = options_.dither ? static_cast<double>(layout_.window) : 0.0;
  double total = 0.0;
  for (int k = 0; k < num_bins_; ++k) {
    power[k] = std::norm(scratch->spectrum[k]) + floor;
    total += power[k];
  }
  return total;
}

}  // namespace vox::features
