// Perceptual linear prediction (Hermansky 1990) and RASTA-PLP (Hermansky & Morgan 1994)
// following Dan Ellis' rastamat rastaplp.m step by step (algorithms.md §5.1): Bark filterbank
// (fft2barkmx, audspec), optional RASTA on log bands, equal loudness and cube-root compression
// (postaud), all-pole fit of the auditory spectrum (dolpc), cepstra (lpc2cep) and liftering.
// Matches the rastamat fixtures in shared/fixtures/rastaplp (tests/audio/rasta_plp_test.cpp).
#pragma once

#include <vector>

#include "audio/rasta_filter.h"

namespace vox::audio {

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

 private:
  PlpOptions options_;
  BarkFilterbank filterbank_;
  RastaFilter rasta_;
  std::vector<double> equal_loudness_;  // postaud eql per band
  std::vector<double> cosines_;         // dolpc's inverse DFT of the symmetric extension
  std::vector<double> lifter_;
};

}  // namespace vox::audio
