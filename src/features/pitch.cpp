// Plain complex products in kissfft (see power_spectrum.cpp); the inputs are finite.
#pragma GCC optimize("cx-limited-range")

#include "features/pitch.h"

#include <algorithm>
#include <cmath>

#include "core/fft_planning.h"
#include "core/error.h"

namespace vox::features {

void PitchOptions::Validate() const {
  if (!(min_hz > 0.0 && max_hz > min_hz)) FailOption("pitch options: need 0 < min_hz < max_hz");
  if (!(window_s * min_hz >= 1.5))
    FailOption("pitch options: a {} s window holds under 1.5 periods of {} Hz", window_s, min_hz);
  if (!(peak_ratio > 0.0 && peak_ratio <= 1.0)) FailOption("pitch options: peak_ratio outside (0, 1]");
  if (!(voicing_threshold >= 0.0 && voicing_threshold < 1.0))
    FailOption("pitch options: voicing_threshold outside [0, 1)");
}

PitchComputer::PitchComputer(const PitchOptions& options, int sample_rate)
    : options_(options), sample_rate_(sample_rate) {
  options_.Validate();
  window_ = static_cast<int>(std::lround(options_.window_s * sample_rate));
  min_lag_ = std::max(2, static_cast<int>(std::floor(sample_rate / options_.max_hz)));
  max_lag_ = static_cast<int>(std::ceil(sample_rate / options_.min_hz));
  if (max_lag_ + 2 >= window_) Fail("pitch options: window too short for {} Hz", options_.min_hz);
  // Zero padding to >= 2 window avoids circular wrap; kissfft handles factors 2, 3, 5.
  nfft_ = 2 * window_;
  if (nfft_ % 4 != 0) nfft_ += 4 - nfft_ % 4;
}

PitchComputer::Scratch PitchComputer::MakeScratch() const {
  Scratch s;
  s.fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  s.frame.assign(nfft_, 0.0);
  s.acf.assign(nfft_, 0.0);
  s.spectrum.assign(nfft_ / 2 + 1, {});
  const std::lock_guard<std::mutex> lock(FftPlanningMutex());  // planning is not thread-safe
  s.fft.fwd(s.spectrum.data(), s.frame.data(), nfft_);  // warm the plan cache
  s.fft.inv(s.acf.data(), s.spectrum.data(), nfft_);
  return s;
}

void PitchComputer::Compute(const float* samples, double* f0_hz, double* voicing,
                            Scratch* scratch) const {
  *f0_hz = 0.0;
  *voicing = 0.0;
  double* x = scratch->frame.data();
  double mean = 0.0;
  for (int i = 0; i < window_; ++i) mean += samples[i];
  mean /= window_;
  double energy = 0.0;
  for (int i = 0; i < window_; ++i) {
    x[i] = samples[i] - mean;
    energy += x[i] * x[i];
  }
  const double rms_db = 10.0 * std::log10(energy / window_ + 1e-30);
  if (rms_db < options_.silence_dbfs) return;
  std::fill(x + window_, x + nfft_, 0.0);
  // Autocorrelation r(tau) by FFT: inverse transform of |X|^2.
  scratch->fft.fwd(scratch->spectrum.data(), x, nfft_);
  for (auto& c : scratch->spectrum) c = std::norm(c);
  double* r = scratch->acf.data();
  scratch->fft.inv(r, scratch->spectrum.data(), nfft_);
  // NSDF n(tau) = 2 r(tau) / m(tau), m updated incrementally; stored back into r.
  double m = 2.0 * energy;
  for (int tau = 0; tau <= max_lag_ + 1; ++tau) {
    if (tau > 0) m -= x[tau - 1] * x[tau - 1] + x[window_ - tau] * x[window_ - tau];
    r[tau] = m > 1e-12 * energy ? 2.0 * r[tau] / m : 0.0;
  }
  // Key maxima: the highest NSDF value between each positive-going zero crossing and the next
  // negative-going one, after leaving the lag-0 lobe; only peaks in [min_lag, max_lag] count.
  auto for_each_key_maximum = [&](auto&& visit) {
    int tau = 1;
    while (tau <= max_lag_ && r[tau] > 0.0) ++tau;
    while (tau <= max_lag_) {
      while (tau <= max_lag_ && r[tau] <= 0.0) ++tau;
      int peak = tau;
      while (tau <= max_lag_ && r[tau] > 0.0) {
        if (r[tau] > r[peak]) peak = tau;
        ++tau;
      }
      if (peak >= min_lag_ && peak <= max_lag_ && visit(peak)) return;
    }
  };
  double best = 0.0;
  for_each_key_maximum([&](int peak) {
    best = std::max(best, r[peak]);
    return false;
  });
  if (best <= 0.0) return;
  int chosen = -1;
  for_each_key_maximum([&](int peak) {
    if (r[peak] < options_.peak_ratio * best) return false;
    chosen = peak;
    return true;
  });
  if (chosen < 0) return;
  // Parabolic interpolation of the peak position and height.
  const double a = r[chosen - 1], b = r[chosen], c = r[chosen + 1];
  const double denom = a - 2.0 * b + c;
  double shift = denom < 0.0 ? 0.5 * (a - c) / denom : 0.0;
  shift = std::clamp(shift, -0.5, 0.5);
  const double height = b - 0.25 * (a - c) * shift;
  *voicing = std::clamp(height, 0.0, 1.0);
  if (*voicing >= options_.voicing_threshold) *f0_hz = sample_rate_ / (chosen + shift);
}

}  // namespace vox::features
