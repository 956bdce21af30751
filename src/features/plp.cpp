#include "features/plp.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "features/lpc.h"
#include "core/error.h"

namespace vox::features {
namespace {

double HzToBark(double hz) { return 6.0 * std::asinh(hz / 600.0); }  // rastamat hz2bark
double BarkToHz(double bark) { return 600.0 * std::sinh(bark / 6.0); }

}  // namespace

RastaFilter::State RastaFilter::MakeState() const {
  State s;
  s.past.assign(num_bands_, {0.0, 0.0, 0.0, 0.0});
  s.previous_output.assign(num_bands_, 0.0);
  return s;
}

void RastaFilter::Apply(double* log_bands, State* state) const {
  const bool started = state->frames_seen >= 4;
  for (int b = 0; b < num_bands_; ++b) {
    std::array<double, 4>& past = state->past[b];
    const double x = log_bands[b];
    double y = 0.0;
    if (started) {
      y = kNumerator[0] * x + kNumerator[1] * past[0] + kNumerator[2] * past[1] +
          kNumerator[3] * past[2] + kNumerator[4] * past[3] + kPole * state->previous_output[b];
    }
    state->previous_output[b] = y;
    past = {x, past[0], past[1], past[2]};
    log_bands[b] = y;
  }
  ++state->frames_seen;
}

void PlpOptions::Validate() const {
  if (order < 1 || order > 32) FailOption("plp options: order {} is outside 1..32", order);
  if (!(lifter >= 0.0 && lifter <= 2.0)) FailOption("plp options: lifter {} is outside [0, 2]", lifter);
  if (!(bark_width > 0.0)) FailOption("plp options: Bark width {} must be positive", bark_width);
}

BarkFilterbank::BarkFilterbank(int num_bins, int sample_rate, double width)
    : num_bins_(num_bins) {
  const int nfft = 2 * (num_bins - 1);  // audspec.m: nfft = (nfreqs - 1) * 2
  // fft2barkmx(nfft, sr, 0, width, 0, sr/2): centres equally spaced in Bark from 0 to Nyquist.
  const double nyquist_bark = HzToBark(sample_rate / 2.0);
  num_bands_ = static_cast<int>(std::ceil(nyquist_bark)) + 1;
  const double step = nyquist_bark / (num_bands_ - 1);
  weights_.assign(static_cast<std::size_t>(num_bands_) * num_bins_, 0.0);
  first_.assign(num_bands_, 0);
  last_.assign(num_bands_, num_bins_ - 1);
  for (int b = 0; b < num_bands_; ++b) {
    const double mid = b * step;
    double* row = &weights_[static_cast<std::size_t>(b) * num_bins_];
    for (int k = 0; k < num_bins_; ++k) {
      const double lof = HzToBark(static_cast<double>(k) * sample_rate / nfft) - mid - 0.5;
      const double hif = lof + 1.0;
      // Flat within +-0.5 Bark, -10 dB/Bark below, -25 dB/Bark above; never truncated.
      row[k] = std::pow(10.0, std::min(0.0, std::min(hif, -2.5 * lof) / width));
    }
    // Skip only weights below 1e-25: their products are under 1e-10 of the dither floor.
    while (first_[b] < num_bins_ - 1 && row[first_[b]] < 1e-25) ++first_[b];
    while (last_[b] > first_[b] && row[last_[b]] < 1e-25) --last_[b];
  }
}

void BarkFilterbank::Apply(const double* power, double* bands) const {
  for (int b = 0; b < num_bands_; ++b) {
    const double* row = &weights_[static_cast<std::size_t>(b) * num_bins_];
    const int n = last_[b] - first_[b] + 1;
    bands[b] = Eigen::Map<const Eigen::VectorXd>(row + first_[b], n)
                   .dot(Eigen::Map<const Eigen::VectorXd>(power + first_[b], n));
  }
}

PlpComputer::PlpComputer(const PlpOptions& options, int num_bins, int sample_rate)
    : options_(options),
      filterbank_((options.Validate(), num_bins), sample_rate, options.bark_width),
      rasta_(filterbank_.num_bands()) {
  const int nb = filterbank_.num_bands();
  // postaud(x, fmax = sr/2): centres bark2hz(linspace(0, hz2bark(fmax), nb)), Hermansky's
  // equal-loudness curve E(w) up to a constant (algorithms.md §5.1 step 4).
  equal_loudness_.resize(nb);
  for (int b = 0; b < nb; ++b) {
    const double f = BarkToHz(b * HzToBark(sample_rate / 2.0) / (nb - 1));
    const double fsq = f * f;
    const double ftmp = fsq + 1.6e5;
    equal_loudness_[b] = (fsq / ftmp) * (fsq / ftmp) * ((fsq + 1.44e6) / (fsq + 9.61e6));
  }
  // dolpc: r = real(ifft([x; x(nb-1:-1:2)])) of length N = 2(nb-1), rows 0..nb-1. For this
  // even extension r_k = (x_0 + (-1)^k x_{nb-1} + 2 sum_{n=1}^{nb-2} x_n cos(pi k n/(nb-1)))/N.
  const int n_ext = 2 * (nb - 1);
  cosines_.assign(static_cast<std::size_t>(nb) * nb, 0.0);
  for (int k = 0; k < nb; ++k)
    for (int n = 0; n < nb; ++n) {
      const double c = std::cos(std::numbers::pi * k * n / (nb - 1));
      cosines_[static_cast<std::size_t>(k) * nb + n] = (n == 0 || n == nb - 1 ? 1.0 : 2.0) * c / n_ext;
    }
  lifter_.resize(num_ceps());
  for (int i = 0; i < num_ceps(); ++i) lifter_[i] = i == 0 ? 1.0 : std::pow(i, options_.lifter);
}

PlpComputer::Scratch PlpComputer::MakeScratch() const {
  Scratch s;
  s.bands.assign(num_bands(), 0.0);
  s.r.assign(num_bands(), 0.0);
  s.a.assign(options_.order + 1, 0.0);
  s.tmp.assign(options_.order + 1, 0.0);
  s.cep.assign(num_ceps(), 0.0);
  return s;
}

void PlpComputer::Compute(const double* power, RastaFilter::State* rasta_state, double* out,
                          Scratch* scratch) const {
  Bands(power, scratch);
  FromBands(rasta_state, out, scratch);
}

void PlpComputer::Bands(const double* power, Scratch* scratch) const {
  // Critical-band integration (audspec).
  filterbank_.Apply(power, scratch->bands.data());
}

void PlpComputer::FromBands(RastaFilter::State* rasta_state, double* out, Scratch* scratch) const {
  const int nb = num_bands();
  double* bands = scratch->bands.data();
  // RASTA on the log bands, back to linear (rastaplp.m: exp(rastafilt(log(aspectrum)))).
  if (options_.rasta) {
    VOX_ASSERT(rasta_state != nullptr);
    for (int b = 0; b < nb; ++b) bands[b] = std::log(std::max(bands[b], 1e-300));
    rasta_.Apply(bands, rasta_state);
    for (int b = 0; b < nb; ++b) bands[b] = std::exp(bands[b]);
  }
  // Equal loudness and intensity-loudness power law (postaud: exponent 0.33, then the edge
  // bands copy their neighbours).
  for (int b = 0; b < nb; ++b) bands[b] = std::pow(equal_loudness_[b] * bands[b], 0.33);
  bands[0] = bands[1];
  bands[nb - 1] = bands[nb - 2];
  // Convert the auditory spectrum to autocorrelation (dolpc).
  double* r = scratch->r.data();
  Eigen::Map<Eigen::VectorXd>(r, nb).noalias() =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          cosines_.data(), nb, nb) *
      Eigen::Map<const Eigen::VectorXd>(bands, nb);
  // Convert autocorrelation to LPC, normalised by the prediction error (a/e).
  double* a = scratch->a.data();
  const double error = std::max(LevinsonDurbin(r, options_.order, a, scratch->tmp.data()), 1e-300);
  for (int i = 0; i <= options_.order; ++i) a[i] /= error;
  // Convert LPC to cepstrum, then lifter.
  LpcToCepstrum(a, options_.order, num_ceps(), out);
  for (int i = 0; i < num_ceps(); ++i) out[i] *= lifter_[i];
}

}  // namespace vox::features
