#include "features/band_energy.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace vox::features {

void BandEnergyOptions::Validate() const {
  if (edges_hz.size() < 2) FailOption("band energy options: need at least two band edges");
  for (std::size_t i = 0; i < edges_hz.size(); ++i) {
    if (!(edges_hz[i] >= 0.0)) FailOption("band energy options: negative edge {} Hz", edges_hz[i]);
    if (i > 0 && !(edges_hz[i] > edges_hz[i - 1]))
      FailOption("band energy options: edges must ascend ({} then {} Hz)", edges_hz[i - 1], edges_hz[i]);
  }
}

BandEnergyComputer::BandEnergyComputer(const BandEnergyOptions& options, int nfft,
                                       int num_bins, int sample_rate)
    : options_(options) {
  options_.Validate();
  const double bin_hz = static_cast<double>(sample_rate) / nfft;
  for (std::size_t i = 0; i + 1 < options_.edges_hz.size(); ++i) {
    const int first = static_cast<int>(std::ceil(options_.edges_hz[i] / bin_hz - 1e-9));
    const double hi = options_.edges_hz[i + 1];
    int last = static_cast<int>(std::ceil(hi / bin_hz - 1e-9)) - 1;  // f < hi
    if (hi >= sample_rate / 2.0) last = num_bins - 1;                 // Nyquist inclusive
    first_.push_back(std::min(first, num_bins));  // == num_bins: band above Nyquist
    last_.push_back(std::min(last, num_bins - 1));
  }
}

std::vector<std::string> BandEnergyComputer::ColumnNames() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i + 1 < options_.edges_hz.size(); ++i)
    names.push_back(fmt::format("energy_{}_{}", std::lround(options_.edges_hz[i]),
                                std::lround(options_.edges_hz[i + 1])));
  return names;
}

void BandEnergyComputer::Compute(const double* power, double* out) const {
  for (int b = 0; b < num_bands(); ++b) {
    double acc = 0.0;
    for (int k = first_[b]; k <= last_[b]; ++k) acc += power[k];
    // A band above Nyquist (e.g. 3-8 kHz edges at 4 kHz sampling) is empty: report the floor.
    out[b] = std::log(std::max(acc, 1e-10));
  }
}

}  // namespace vox::features
