// RASTA band-pass filtering of log critical-band energies along time, as rastamat rastafilt.m
// (Hermansky & Morgan 1994; algorithms.md §5.1 step 3): numerator [0.2 0.1 0 -0.1 -0.2],
// denominator [1 -0.94]. The first four output frames are 0 (the filter's start-up); from the
// fifth, y[n] = sum_k numer[k] x[n-k] + 0.94 y[n-1] with the recursion started from y = 0,
// which is what MATLAB's filter() gives with the state left by FIR-filtering frames 1-4.
// Causal, so it streams: the caller owns one State per utterance.
#pragma once

#include <array>
#include <vector>

namespace vox::audio {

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

}  // namespace vox::audio
