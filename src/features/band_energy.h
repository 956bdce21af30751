// Log energy in fixed frequency bands of the rastamat power spectrum, the "energy in sonorant
// frequency bands" the paper (TR-98-20 §2.1) experiments with. Bands are half-open [lo, hi)
// in Hz over FFT bin centres, with hi clipped to Nyquist (inclusive there), so at 8 kHz the
// 3000-8000 band covers 3000-4000 Hz. The dither floor in every bin keeps logs finite.
#pragma once

#include <string>
#include <vector>

namespace vox::features {

struct BandEnergyOptions {
  // 80-1000 Hz: voicing and F1; 1000-3000: F2/F3 (place of articulation); 3000-8000:
  // frication and bursts. Edges in Hz, ascending; n+1 edges make n bands.
  std::vector<double> edges_hz = {80.0, 1000.0, 3000.0, 8000.0};
  void Validate() const;
};

class BandEnergyComputer {
 public:
  // nfft: FFT length; num_bins: spectrum rows actually present (PowerSpectrumComputer).
  BandEnergyComputer(const BandEnergyOptions& options, int nfft, int num_bins, int sample_rate);
  int num_bands() const { return static_cast<int>(first_.size()); }
  // "energy_80_1000", ... (edges as written in the options, in whole Hz).
  std::vector<std::string> ColumnNames() const;
  // power: num_bins values; out: num_bands() natural-log energies.
  void Compute(const double* power, double* out) const;

 private:
  BandEnergyOptions options_;
  std::vector<int> first_, last_;  // inclusive bin ranges, last_ < first_ for an empty band
};

}  // namespace vox::features
