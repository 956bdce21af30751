// Perceptual linear prediction (Hermansky 1990) and RASTA-PLP (Hermansky & Morgan 1994)
// following Dan Ellis' rastamat rastaplp.m step by step (algorithms.md §5.1): Bark filterbank
// (fft2barkmx, audspec), optional RASTA on log bands, equal loudness and cube-root compression
// (postaud), all-pole fit of the auditory spectrum (dolpc), cepstra (lpc2cep) and liftering.
// Matches the rastamat fixtures in shared/fixtures/rastaplp (tests/audio/rasta_plp_test.cpp).
#pragma once

#include <array>
#include <vector>

namespace vox::features {

// RASTA band-pass filtering of log critical-band energies along time, as rastamat rastafilt.m
// (Hermansky & Morgan 1994; algorithms.md §5.1 step 3): numerator [0.2 0.1 0 -0.1 -0.2],
// denominator [1 -0.94]. The first four output frames are 0 (the filter's start-up); from the
// fifth, y[n] = sum_k numer[k] x[n-k] + 0.94 y[n-1] with the recursion started from y = 0,
// which is what MATLAB's filter() gives with the state left by FIR-filtering frames 1-4.
// Causal, so it streams: the caller owns one State per utterance.
class RastaFilter {
 public:
  // Per-utterance history: the last four inputs and the previous output of every band.
  struct State {
    std::vector<std::array<double, 4>> past;  // past[b][j] = x[n-1-j]
    std::vector<double> previous_output;
    long frames_seen = 0;
  };

  explicit RastaFilter(int num_bands) : num_bands_(num_bands) {}
  int num_bands() const { return num_bands_; }
  State MakeState() const;
  // Filters one frame in place: log_bands[b] <- y[n] for band b.
  void Apply(double* log_bands, State* state) const;

  // rastamat's filter: numer = -[-2 -1 0 1 2] / 10, pole 0.94 (the 1994 paper's pole is 0.98;
  // rastamat and ICSI rasta use 0.94, algorithms.md §5.1 step 3).
  static constexpr std::array<double, 5> kNumerator = {0.2, 0.1, 0.0, -0.1, -0.2};
  static constexpr double kPole = 0.94;

 private:
  int num_bands_;
};

struct PlpOptions {
  // 8: rastaplp.m's default modelorder, giving 9 cepstra c0..c8 (c0 = log gain).
  int order = 8;
  // 0.6: rastaplp.m's lifter exponent, c_i *= i^0.6, to even out the cepstral variances.
  double lifter = 0.6;
  // true for RASTA-PLP (dorasta = 1): removes slowly varying channel effects; false is PLP.
  bool rasta = true;
  // 1.0 Bark: fft2barkmx's default filter width.
  double bark_width = 1.0;
  void Validate() const;
};

// rastamat fft2barkmx as audspec.m calls it: for a spectrum of `num_bins` rows it assumes
// nfft = 2 (num_bins - 1) and places nfilts = ceil(hz2bark(sr/2)) + 1 filters over those rows.
class BarkFilterbank {
 public:
  BarkFilterbank(int num_bins, int sample_rate, double width);
  int num_bands() const { return num_bands_; }
  int num_bins() const { return num_bins_; }
  // bands[b] = sum_k W(b, k) power[k] (audspec with sumpower).
  void Apply(const double* power, double* bands) const;

 private:
  int num_bands_, num_bins_;
  std::vector<double> weights_;  // num_bands x num_bins, row-major
  std::vector<int> first_, last_;  // bins where a row's weight exceeds 1e-30 of its peak
};

class PlpComputer {
 public:
  struct Scratch {
    std::vector<double> bands, r, a, tmp, cep;
  };

  // num_bins: rows of the power spectrum (PowerSpectrumComputer::num_bins()).
  PlpComputer(const PlpOptions& options, int num_bins, int sample_rate);
  int num_ceps() const { return options_.order + 1; }
  int num_bands() const { return filterbank_.num_bands(); }
  const BarkFilterbank& filterbank() const { return filterbank_; }
  Scratch MakeScratch() const;
  RastaFilter::State MakeRastaState() const { return rasta_.MakeState(); }

  // power: the rastamat power spectrum (PowerSpectrumComputer); out: num_ceps() liftered
  // cepstra c0..c_order. `rasta_state` is required when options.rasta and ignored otherwise.
  void Compute(const double* power, RastaFilter::State* rasta_state, double* out,
               Scratch* scratch) const;
  // Compute() in two steps, so the critical-band powers can be changed in between (noise
  // suppression): Bands() fills scratch->bands; FromBands() continues from them.
  void Bands(const double* power, Scratch* scratch) const;
  void FromBands(RastaFilter::State* rasta_state, double* out, Scratch* scratch) const;

 private:
  PlpOptions options_;
  BarkFilterbank filterbank_;
  RastaFilter rasta_;
  std::vector<double> equal_loudness_;  // postaud eql per band
  std::vector<double> cosines_;         // dolpc's inverse DFT of the symmetric extension
  std::vector<double> lifter_;
};

}  // namespace vox::features
